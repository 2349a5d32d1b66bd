#pragma once
// The normalised spec a result reports: every default filled in, physical inputs echoed next to
// the dimensionless numbers derived from them; and the scene such a spec describes.
#include "sim/scene.hpp"

#include <nlohmann/json.hpp>

namespace ghostflow::spec {

// The spec as run. `original` is the job as submitted (already accepted by parse_job); only its
// physical membrane inputs are taken from it, everything else comes from the scene.
nlohmann::json normalised_spec(const sim::Scene& scene, const nlohmann::json& original);

// The scene of a normalised spec (as stored with every job). Its membranes carry G (and beta, kb)
// next to the physical inputs they came from, which parse_job would call conflicting: the echoes
// are dropped before parsing. Throws SpecException like parse_job.
sim::Scene parse_normalised(const nlohmann::json& normalised);

}  // namespace ghostflow::spec
