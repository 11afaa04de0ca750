// A blend of real fillers: components, each a particle shape with a size distribution (model/size_distribution.h)
// and an amount, turned into what a simulation holds: per component and size class, sphere types scaled to the
// class's size, one body template and a whole number of bodies.
//
// A class of size d is the component's shape scaled by f = d / d_ref, where d_ref is the equivalent-volume
// diameter of the shape built from its sphere types as defined ((6 V / pi)^(1/3), V its particle volume by the
// scene's volume convention; a free sphere's d_ref is its Barker-Henderson diameter). Every length of the
// particle scales with f: its types' sigma (so their BH diameters and contact lengths), an explicit site
// spacing, a cluster's positions. Masses scale with volume from the blend's finest class: a sphere of a class of
// size d weighs its reference type's mass times (d / d_finest)^3, d_finest the smallest class diameter of all the
// blend's components, so the finest spheres keep the scene's masses (and the time step they set) and every
// coarser one has the density of the finest. Equal masses would not do: a coarse sphere of mass 1 among fines
// 20 times smaller has ~2000 DPD partners, whose summed friction kappa sum w^2 / m (~10^3 per unit time) the
// explicit integrator overshoots at any usable time step (a 20:1 binary heats from kT to 22 kT in six steps).
// With masses ~ d^3 that rate falls as 1 / d. No equilibrium average depends on the masses (the packing at a
// pressure is a configurational property), and a coarse particle's motion among many partners is
// friction-limited (diffusion kT / sum of its frictions, whatever its mass), so the heavier masses cost no
// sampling. The component's density enters only where mass fractions become volume fractions.
//
// The bodies asked for are shared between the components by number in proportion to volume fraction over mean
// particle volume (iterated with each component's sample, whose fine cut may rise, until the counts settle);
// each component is then sampled by sample_size_classes. Everything is deterministic.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "model/params.h"
#include "model/size_classes.h"
#include "model/size_distribution.h"
#include "model/sphere_type.h"
#include "model/template_spec.h"

namespace fpk {

struct ComponentSpec {
  std::string name;
  TemplateSpec shape;    // the particle at its types' own size
  SizeDistribution psd;  // equivalent-volume diameters, internal length unit
  // The amount: a volume fraction of the solids, or a mass fraction with the component's density (any unit,
  // the same for every component). Exactly one of volume_fraction, mass_fraction is > 0.
  double volume_fraction = 0.0;
  double mass_fraction = 0.0;
  double density = 0.0;
  std::string psd_origin;  // how the distribution was obtained, when not given directly (a d10/d50/d90 fit)
};

struct BlendSpec {
  std::vector<ComponentSpec> components;
  size_t bodies = 0;      // over all components
  SizeSampling sampling;  // for every component
};

// What a component became.
struct ComponentPlan {
  std::string name;
  std::optional<SizeDistribution> psd;  // the component's distribution (always set; optional only for the default)
  std::string psd_origin;               // ComponentSpec::psd_origin
  double reference_diameter = 0.0;  // d_ref: the shape's equivalent-volume diameter at its types' own size
  double volume_share_asked = 0.0;  // of the blend's solids (mass fractions converted by the densities)
  double volume_share_given = 0.0;  // of the sample's solids
  SizeSample sample;                // its classes, finest first
  std::vector<int> class_template;  // per class: the template index its bodies use, -1 for no body
};

// Appends the blend's sphere types, templates and body counts to types / templates / counts, and the exponent
// overrides of the derived types (a derived pair gets its reference pair's n_pair) to params.n_overrides.
// particle_volume(types, templ) gives a template's particle volume as the set-up would build it (types: the
// list templ's type indices refer to). Throws fpk::Error naming the component on a blend it cannot sample.
std::vector<ComponentPlan> add_components(
    const BlendSpec& blend, std::vector<SphereType>& types, std::vector<TemplateSpec>& templates,
    std::vector<int>& counts, Params& params,
    const std::function<double(const std::vector<SphereType>&, const TemplateSpec&)>& particle_volume);

}  // namespace fpk
