# fillerpack from Julia through the C ABI (capi/fillerpack.h) with ccall: the same checks as the Fortran host
# tests tests/fortran/host_test.f90 and tests/fortran/blend_test.f90. Not run by the test suite (see README.md).
#
#   FILLERPACK_LIB=/path/to/libfillerpack.so julia fillerpack_example.jl [GOLDEN_HASH_FILE [SCENE_FILE
#       [BLEND_SCENE_FILE]]]
#
# Defaults: the library "libfillerpack" (found on the system library path), and the repository's
# tests/golden/hosts_100steps.hash, tests/data/hosts.scene and tests/data/blend.scene.
#
# C -> Julia types: fpk_status (a C enum) -> Cint, int32_t -> Int32, int64_t -> Int64, uint64_t -> UInt64,
# double -> Cdouble, const char* -> Cstring, fpk_sim* -> Ptr{Cvoid}, fpk_sim** -> Ref{Ptr{Cvoid}},
# T* results -> Ref{T}, buffers -> Vector{T} (passed as Ptr{T}), fpk_progress_fn -> Ptr{Cvoid} from @cfunction.

const LIB = get(ENV, "FILLERPACK_LIB", "libfillerpack")

# Status codes (enum fpk_status, pinned values)
const FPK_OK = Cint(0)
const FPK_ERR_NULL = Cint(1)
const FPK_ERR_INVALID = Cint(2)
const FPK_ERR_IO = Cint(3)
const FPK_ERR_NUMERIC = Cint(4)
const FPK_ERR_BUFFER_SIZE = Cint(5)
const FPK_ERR_STATE = Cint(6)
const FPK_CANCELLED = Cint(7)
const FPK_ERR_INTERNAL = Cint(99)
# fpk_sim_set_cutoff / fpk_sim_set_integrator values
const FPK_CUTOFF_GLOBAL = Int32(0)
const FPK_CUTOFF_PER_PAIR = Int32(1)
const FPK_INTEGRATOR_NO_SQUISH = Int32(0)
const FPK_INTEGRATOR_FINCHAM = Int32(1)
const FPK_ABI_VERSION = Int32(1)
# fpk_sim_add_component size-distribution forms (what psd holds: see capi/fillerpack.h)
const FPK_PSD_LOG_NORMAL = Int32(0)
const FPK_PSD_ROSIN_RAMMLER = Int32(1)
const FPK_PSD_POWER_LAW = Int32(2)
const FPK_PSD_QUANTILES_LOG_NORMAL = Int32(3)
const FPK_PSD_QUANTILES_ROSIN_RAMMLER = Int32(4)
const FPK_PSD_TABLE = Int32(5)

last_error() = unsafe_string(ccall((:fpk_last_error, LIB), Cstring, ()))
version() = unsafe_string(ccall((:fpk_version, LIB), Cstring, ()))

function check(status::Cint, what::AbstractString)
    status == FPK_OK || error("$what returned status $status: $(last_error())")
    return nothing
end

# fpk_progress_fn: int32_t (*)(int64_t step, void* user); user points at a Ref{Vector{Int64}} of the steps seen.
function on_progress(step::Int64, user::Ptr{Cvoid})::Int32
    steps = unsafe_pointer_to_objref(user)::Base.RefValue{Vector{Int64}}
    push!(steps[], step)
    return Int32(0)  # nonzero would stop the run (FPK_CANCELLED)
end

# tests/data/blend.scene through the setup calls: one glass-bead component (log-normal, median 1, geometric
# standard deviation 1.35) of a one-type sphere blend in 1500 bodies, NPT at p* = 1, per-pair cutoffs.
function blend_by_calls()
    simref = Ref{Ptr{Cvoid}}(C_NULL)
    check(ccall((:fpk_sim_create, LIB), Cint, (Ref{Ptr{Cvoid}},), simref), "fpk_sim_create")
    sim = simref[]
    glass = Ref{Int32}(-1)
    check(ccall((:fpk_sim_add_sphere_type, LIB), Cint,
                (Ptr{Cvoid}, Cstring, Cdouble, Cdouble, Cdouble, Ref{Int32}),
                sim, "glass", 1.0, 1.0, 1.0, glass), "fpk_sim_add_sphere_type glass")
    bead = Ref{Int32}(-1)
    check(ccall((:fpk_sim_add_sphere_template, LIB), Cint, (Ptr{Cvoid}, Int32, Ref{Int32}),
                sim, glass[], bead), "fpk_sim_add_sphere_template")
    psd = Cdouble[1.0, 1.35]  # median, geometric standard deviation
    component = Ref{Int32}(-1)
    check(ccall((:fpk_sim_add_component, LIB), Cint,
                (Ptr{Cvoid}, Cstring, Int32, Int32, Ptr{Cdouble}, Int64, Cdouble, Cdouble, Cdouble, Ref{Int32}),
                sim, "beads", bead[], FPK_PSD_LOG_NORMAL, psd, length(psd), 1.0, 0.0, 0.0, component),
          "fpk_sim_add_component")
    component[] == 0 || error("the first component is not 0")
    # 1500 bodies, automatic classes, 0.5 % fine and coarse tails, start packing fraction 0.1
    check(ccall((:fpk_sim_set_blend, LIB), Cint, (Ptr{Cvoid}, Int64, Int32, Cdouble, Cdouble, Int32, Cdouble),
                sim, 1500, 0, 0.005, 0.005, 0, 0.1), "fpk_sim_set_blend")
    check(ccall((:fpk_sim_set_cutoff, LIB), Cint, (Ptr{Cvoid}, Int32, Cdouble), sim, FPK_CUTOFF_PER_PAIR, 0.0),
          "fpk_sim_set_cutoff")
    check(ccall((:fpk_sim_set_timestep, LIB), Cint, (Ptr{Cvoid}, Cdouble), sim, 0.002), "fpk_sim_set_timestep")
    check(ccall((:fpk_sim_set_pressure_star, LIB), Cint, (Ptr{Cvoid}, Cdouble), sim, 1.0),
          "fpk_sim_set_pressure_star")
    check(ccall((:fpk_sim_set_seed, LIB), Cint, (Ptr{Cvoid}, UInt64), sim, 11), "fpk_sim_set_seed")
    return sim
end

# Component 0's size classes (finest first) and sample; checks they hold every body and that the given volume
# shares sum to 1.
function print_sample(sim::Ptr{Cvoid}, what::AbstractString)
    classes = Ref{Int64}(0)
    check(ccall((:fpk_sim_component_class_count, LIB), Cint, (Ptr{Cvoid}, Int32, Ref{Int64}), sim, 0, classes),
          "fpk_sim_component_class_count")
    total = 0
    given_sum = 0.0
    for k in 0:(classes[] - 1)
        d = Ref{Cdouble}(0.0)
        n = Ref{Int64}(0)
        asked = Ref{Cdouble}(0.0)
        given = Ref{Cdouble}(0.0)
        templ = Ref{Int32}(-1)
        check(ccall((:fpk_sim_component_class, LIB), Cint,
                    (Ptr{Cvoid}, Int32, Int64, Ref{Cdouble}, Ref{Int64}, Ref{Cdouble}, Ref{Cdouble}, Ref{Int32}),
                    sim, 0, k, d, n, asked, given, templ), "fpk_sim_component_class")
        println("$what: class $k: diameter $(d[]), $(n[]) bodies, share asked $(asked[]), given $(given[]), ",
                "template $(templ[])")
        total += n[]
        given_sum += given[]
    end
    fine = Ref{Cdouble}(0.0)
    coarse = Ref{Cdouble}(0.0)
    ks = Ref{Cdouble}(0.0)
    share = Ref{Cdouble}(0.0)
    check(ccall((:fpk_sim_component_sample, LIB), Cint,
                (Ptr{Cvoid}, Int32, Ref{Cdouble}, Ref{Cdouble}, Ref{Cdouble}, Ref{Cdouble}),
                sim, 0, fine, coarse, ks, share), "fpk_sim_component_sample")
    println("$what: fine tail $(fine[]), coarse tail $(coarse[]), KS distance $(ks[]), volume share $(share[])")
    total == 1500 || error("$what: the classes hold $total bodies, not 1500")
    abs(given_sum - 1.0) < 1e-12 || error("$what: the given volume shares sum to $given_sum, not 1")
    return nothing
end

# The blend by setup calls and from the scene file: the same state hash after 40 steps.
function blend_checks(blend_scene_path::AbstractString)
    sim = blend_by_calls()
    try
        check(ccall((:fpk_sim_run, LIB), Cint, (Ptr{Cvoid}, Int64), sim, 40), "fpk_sim_run (blend)")
        print_sample(sim, "built blend")
        built_hash = Ref{UInt64}(0)
        check(ccall((:fpk_sim_state_hash, LIB), Cint, (Ptr{Cvoid}, Ref{UInt64}), sim, built_hash),
              "fpk_sim_state_hash")
        sceneref = Ref{Ptr{Cvoid}}(C_NULL)
        check(ccall((:fpk_sim_from_scene, LIB), Cint, (Cstring, Ref{Ptr{Cvoid}}), blend_scene_path, sceneref),
              "fpk_sim_from_scene $blend_scene_path")
        try
            check(ccall((:fpk_sim_run, LIB), Cint, (Ptr{Cvoid}, Int64), sceneref[], 40), "fpk_sim_run")
            scene_hash = Ref{UInt64}(0)
            check(ccall((:fpk_sim_state_hash, LIB), Cint, (Ptr{Cvoid}, Ref{UInt64}), sceneref[], scene_hash),
                  "fpk_sim_state_hash")
            hex_built = string(built_hash[], base = 16, pad = 16)
            hex_scene = string(scene_hash[], base = 16, pad = 16)
            println("blend: built $hex_built, scene $hex_scene")
            hex_built == hex_scene || error("the blend by setup calls and the scene's differ after 40 steps")
        finally
            ccall((:fpk_sim_destroy, LIB), Cvoid, (Ptr{Cvoid},), sceneref[])
        end
    finally
        ccall((:fpk_sim_destroy, LIB), Cvoid, (Ptr{Cvoid},), sim)
    end
    return nothing
end

function main(args)
    root = normpath(joinpath(@__DIR__, "..", ".."))
    golden_path = length(args) >= 1 ? args[1] : joinpath(root, "tests", "golden", "hosts_100steps.hash")
    scene_path = length(args) >= 2 ? args[2] : joinpath(root, "tests", "data", "hosts.scene")
    blend_scene_path = length(args) >= 3 ? args[3] : joinpath(root, "tests", "data", "blend.scene")
    golden = lowercase(strip(readline(golden_path)))
    occursin(r"^[0-9a-f]{16}$", golden) || error("the golden hash is not 16 hex digits: '$golden'")

    println("fillerpack ", version())
    abi = ccall((:fpk_abi_version, LIB), Int32, ())
    abi == FPK_ABI_VERSION || error("fpk_abi_version() = $abi, this example expects $FPK_ABI_VERSION")

    # ---- 1. the scene of tests/data/hosts.scene through the setup calls ----
    simref = Ref{Ptr{Cvoid}}(C_NULL)
    check(ccall((:fpk_sim_create, LIB), Cint, (Ref{Ptr{Cvoid}},), simref), "fpk_sim_create")
    sim = simref[]
    sim == C_NULL && error("fpk_sim_create gave NULL")
    try
        type_c = Ref{Int32}(-1)
        type_s = Ref{Int32}(-1)
        check(ccall((:fpk_sim_add_sphere_type, LIB), Cint,
                    (Ptr{Cvoid}, Cstring, Cdouble, Cdouble, Cdouble, Ref{Int32}),
                    sim, "c", 1.0, 1.0, 1.0, type_c), "fpk_sim_add_sphere_type c")
        check(ccall((:fpk_sim_add_sphere_type, LIB), Cint,
                    (Ptr{Cvoid}, Cstring, Cdouble, Cdouble, Cdouble, Ref{Int32}),
                    sim, "s", 1.2, 1.0, 1.0, type_s), "fpk_sim_add_sphere_type s")
        templ_cube = Ref{Int32}(-1)
        templ_sphere = Ref{Int32}(-1)
        check(ccall((:fpk_sim_add_cube_template, LIB), Cint,
                    (Ptr{Cvoid}, Int32, Int32, Int32, Cdouble, Ref{Int32}),
                    sim, type_c[], 3, 1, 0.0, templ_cube), "fpk_sim_add_cube_template")
        check(ccall((:fpk_sim_add_sphere_template, LIB), Cint, (Ptr{Cvoid}, Int32, Ref{Int32}),
                    sim, type_s[], templ_sphere), "fpk_sim_add_sphere_template")
        (templ_cube[], templ_sphere[]) == (0, 1) || error("template indices are not 0, 1")
        check(ccall((:fpk_sim_set_exponent, LIB), Cint, (Ptr{Cvoid}, Int32), sim, 12), "fpk_sim_set_exponent")
        check(ccall((:fpk_sim_set_kappa, LIB), Cint, (Ptr{Cvoid}, Cdouble), sim, 4.5), "fpk_sim_set_kappa")
        check(ccall((:fpk_sim_set_timestep, LIB), Cint, (Ptr{Cvoid}, Cdouble), sim, 0.005), "fpk_sim_set_timestep")
        check(ccall((:fpk_sim_set_tau_p, LIB), Cint, (Ptr{Cvoid}, Cdouble), sim, 5.0), "fpk_sim_set_tau_p")
        check(ccall((:fpk_sim_set_seed, LIB), Cint, (Ptr{Cvoid}, UInt64), sim, 7), "fpk_sim_set_seed")
        check(ccall((:fpk_sim_set_pressure_star, LIB), Cint, (Ptr{Cvoid}, Cdouble), sim, 2.0),
              "fpk_sim_set_pressure_star")
        counts = Int64[8, 8]  # bodies per template, in template order
        check(ccall((:fpk_sim_place_on_lattice, LIB), Cint, (Ptr{Cvoid}, Ptr{Int64}, Int64, Cdouble, Int32),
                    sim, counts, length(counts), 0.0, 1), "fpk_sim_place_on_lattice")

        progress = @cfunction(on_progress, Int32, (Int64, Ptr{Cvoid}))
        seen = Ref(Int64[])
        done = Ref{Int64}(-1)
        GC.@preserve seen begin
            check(ccall((:fpk_sim_run_with_progress, LIB), Cint,
                        (Ptr{Cvoid}, Int64, Int64, Ptr{Cvoid}, Ptr{Cvoid}, Ref{Int64}),
                        sim, 100, 10, progress, pointer_from_objref(seen), done), "fpk_sim_run_with_progress")
        end
        println("built scene: progress calls $(length(seen[])), steps $(seen[]), done $(done[])")
        seen[] == collect(Int64, 10:10:100) || error("the progress callback did not see steps 10, 20, ..., 100")
        done[] == 100 || error("done is not 100")

        built_hash = Ref{UInt64}(0)
        check(ccall((:fpk_sim_state_hash, LIB), Cint, (Ptr{Cvoid}, Ref{UInt64}), sim, built_hash),
              "fpk_sim_state_hash")
        hex_built = string(built_hash[], base = 16, pad = 16)
        println("built scene: state hash $hex_built, golden $golden")
        hex_built == golden || error("the built scene's hash differs from the golden hash")

        # ---- 2. the same scene from the scene file ----
        sceneref = Ref{Ptr{Cvoid}}(C_NULL)
        check(ccall((:fpk_sim_from_scene, LIB), Cint, (Cstring, Ref{Ptr{Cvoid}}), scene_path, sceneref),
              "fpk_sim_from_scene $scene_path")
        try
            check(ccall((:fpk_sim_run, LIB), Cint, (Ptr{Cvoid}, Int64), sceneref[], 100), "fpk_sim_run")
            scene_hash = Ref{UInt64}(0)
            check(ccall((:fpk_sim_state_hash, LIB), Cint, (Ptr{Cvoid}, Ref{UInt64}), sceneref[], scene_hash),
                  "fpk_sim_state_hash")
            hex_scene = string(scene_hash[], base = 16, pad = 16)
            println("scene file:  state hash $hex_scene, golden $golden")
            hex_scene == golden || error("the scene file's hash differs from the golden hash")
        finally
            ccall((:fpk_sim_destroy, LIB), Cvoid, (Ptr{Cvoid},), sceneref[])
        end

        # ---- 3. centres: finite and inside [0, box) ----
        bodies = Ref{Int64}(0)
        spheres = Ref{Int64}(0)
        check(ccall((:fpk_sim_counts, LIB), Cint, (Ptr{Cvoid}, Ref{Int64}, Ref{Int64}), sim, bodies, spheres),
              "fpk_sim_counts")
        volume = Ref{Cdouble}(0.0)
        check(ccall((:fpk_sim_volume, LIB), Cint, (Ptr{Cvoid}, Ref{Cdouble}), sim, volume), "fpk_sim_volume")
        box = cbrt(volume[])
        centres = Vector{Cdouble}(undef, 3 * bodies[])
        check(ccall((:fpk_sim_get_centres, LIB), Cint, (Ptr{Cvoid}, Ptr{Cdouble}, Int64),
                    sim, centres, length(centres)), "fpk_sim_get_centres")
        all(isfinite, centres) || error("a centre is not finite")
        all(x -> 0 <= x < box * (1 + 1e-12), centres) || error("a centre is outside the box")
        println("bodies $(bodies[]), spheres $(spheres[]), box $box, ",
                "centres in [$(minimum(centres)), $(maximum(centres))]")

        # a buffer one element too short: FPK_ERR_BUFFER_SIZE and a message
        status = ccall((:fpk_sim_get_centres, LIB), Cint, (Ptr{Cvoid}, Ptr{Cdouble}, Int64),
                       sim, centres, length(centres) - 1)
        message = last_error()
        println("short buffer: status $status: $message")
        status == FPK_ERR_BUFFER_SIZE || error("a too-small buffer did not give FPK_ERR_BUFFER_SIZE")
        isempty(message) && error("a too-small buffer gave no error message")
    finally
        ccall((:fpk_sim_destroy, LIB), Cvoid, (Ptr{Cvoid},), sim)
    end

    # ---- 4. the blend of tests/data/blend.scene through the setup calls and from the file ----
    blend_checks(blend_scene_path)
    println("Julia host: all checks passed")
    return nothing
end

main(ARGS)
