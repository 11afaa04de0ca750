"""The objects compiled for x86-64-v3 or -v4 (lib/platform/isa_variant.h) define no weak or unique symbol: an
inline function of external linkage compiled there (a std:: container's member, say) would be one copy among
the baseline objects' copies, and the linker may keep the AVX-512 one for every caller, which then faults on a
CPU without it. A control object of the baseline, which does define such symbols, proves the check sees them.

usage: isa_variant_symbols.py NM CONTROL_SUFFIX OBJECTS   (the objects of fillerpack_core, joined by |)"""
import re
import subprocess
import sys

nm, control_suffix, objects = sys.argv[1], sys.argv[2], sys.argv[3].split("|")
variants = [o for o in objects if re.search(r"_x86_v[34]\.cpp\.o(bj)?$", o)]
controls = [o for o in objects if o.endswith(control_suffix)]


def shared_symbols(obj):
    out = subprocess.run([nm, "--defined-only", "-P", "-C", obj], check=True, capture_output=True, text=True).stdout
    found = []
    for line in out.splitlines():
        # -P: "name type [value size]"; the demangled name may contain spaces, the type is the field after it
        m = re.match(r"^(.*) ([A-Za-z]) ?([0-9a-f]+)? ?([0-9a-f]+)?$", line)
        if m and m.group(2) in "WVu":
            found.append(m.group(1))
    return found


failed = False
if len(variants) < 4:
    print("FAIL: expected at least four per-level objects among %d, found %s" % (len(objects), variants))
    failed = True
for o in variants:
    s = shared_symbols(o)
    if s:
        failed = True
        print("FAIL: %s defines %d weak or unique symbol(s), e.g. %s" % (o, len(s), "; ".join(s[:3])))
if len(controls) != 1 or not shared_symbols(controls[0]):
    print("FAIL: the control object (*%s) is missing or shows no weak symbol: the check cannot see them" %
          control_suffix)
    failed = True
if failed:
    sys.exit(1)
print("%d per-level objects define no weak or unique symbol (control %s has %d)" %
      (len(variants), controls[0].rsplit("/", 1)[-1], len(shared_symbols(controls[0]))))
