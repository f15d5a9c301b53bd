// A prediction with its own discretization error: meshes coarser around and along, Richardson per direction.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/geometry/panel_count.hpp"
#include "model/prediction/prediction.hpp"

namespace tl::model {

// The estimated error of one quantity of the finest mesh, in the quantity's own units. Missing
// (no `error`) when it cannot be estimated honestly; `why` then says why.
struct ErrorEstimate {
  std::optional<double> error;  // |reported − converged| estimated, ≥ 0
  std::optional<double> order;  // the observed order (of the larger part), when one was observed
  std::string why;              // why missing; empty when there is an error
  // The signed error the extrapolation puts on the reported value (reported − converged); 0 when
  // no order was observed (then `error` is a bound around the reported value).
  double shift = 0.0;
  // The error of each direction's part alone (panels around; panels along), when combined.
  std::optional<double> around, along;
};

// How the coarser meshes are chosen and judged (docs/biem.md, "The discretization error").
struct ErrorEstimateOptions {
  // Each direction is refined on its own, the other count kept: the panels around and along
  // have errors of opposite sign for most quantities, so the two parts converge at different
  // rates and their sum shows no clean order (docs/biem.md). Around: the counts /1.5 and /2.25;
  // along: /1.25 and /1.5, since the along meshes are pre-asymptotic sooner (cosine stations,
  // pole triangles): at /2.25 along the sphere's observed order is 2.5–3.2, at /1.5 it is 1.8–2.2.
  bool estimate = true;  // false: the finest mesh alone, every error missing ("not estimated")
  std::array<double, 2> around_factors{1.5, 2.25};
  std::array<double, 2> along_factors{1.25, 1.5};
  int min_around = 8;      // the coarsest mesh's least panels around …
  int min_along = 8;       // … and along: below this the error is not in its asymptotic range
  double formal_order = 2.0;                    // flat constant-strength panels
  double min_order = 1.0, max_order = 4.0;      // a sane observed order (half to twice formal)
  double safety_three = 1.25, safety_two = 3.0;  // Roache's factors for three / two meshes
  // The finest relative error the estimate claims: round-off and the mixed around-along term
  // (a few % of the parts, measured) lie below it; 1e-4 is twenty times below the issue's
  // tightest goal (0.2 %).
  double relative_resolution = 1e-4;
};

// The finest mesh's prediction (what is reported) and the error of each coefficient.
struct PredictionWithError {
  Prediction finest;
  std::vector<PanelCount> meshes;  // finest first, then the coarser around, then along
  // What each of `meshes` gave (the values the estimate compared), in the same order.
  std::vector<Coefficients> coefficients_on;
  std::vector<Matrix6> added_mass_on;
  ErrorEstimate cs, cm, cx, cz;
  // Per entry, in the entry's units (kg, kg·m, kg·m²); NaN where missing (added mass not
  // computed, or an entry that could not be estimated).
  Matrix6 added_mass_error = Matrix6::Constant(std::numeric_limits<double>::quiet_NaN());
  std::string method;  // "5 meshes 24x48; around 16x48, 10x48; along 24x38, 24x32 (…)", for people
};

// Builds the placed mesh of the one vehicle at a panel count; every level is the same body at
// the same placement, only the panel count differs.
using MeshForCount = std::function<Mesh(PanelCount)>;

// The panel counts solved for `finest` (finest first): up to two meshes coarser around only
// (by options.around_factors, the count along kept), then up to two coarser along only. Each
// count keeps its parity (an odd count around puts a panel, an even one a vertex, at the bottom
// facing the wall). A direction gets fewer meshes when its count would fall below the minimum;
// `why` says so, and with no coarser mesh in a direction nothing can be estimated.
std::vector<PanelCount> nested_counts(PanelCount finest, const ErrorEstimateOptions& options,
                                      std::string* why = nullptr);

// The error of the finest of two or three values of one quantity along one refinement, f[0] on
// the finest mesh, h[k] the mesh size of each (any unit: only ratios matter). With three, the
// observed order (Celik et al.) is checked, and the converged value is taken between the
// extrapolations at the formal and at the observed order: `shift` is their middle, `error` is
// |shift| plus the larger of half their spread and Roache's margin (safety_three − 1)|shift|.
// The error is so never smaller than either extrapolation. Two values: Roache's two-mesh rule
// (formal order, safety_two). Missing when the three changes are oscillating or growing, or
// when the observed order lies outside [min_order, max_order].
ErrorEstimate richardson_error(const std::vector<double>& f, const std::vector<double>& h,
                               const ErrorEstimateOptions& options);

// The error of one direction's part: richardson_error of its three values, or, where that finds
// no order, Roache's two-mesh bound (formal order, safety_two) on the coarser mesh that changed
// the value most, with no shift.
ErrorEstimate direction_error(const std::vector<double>& f, const std::vector<double>& h,
                              const ErrorEstimateOptions& options);

// "5 meshes 24x48; around 16x48, 10x48; along 24x38, 24x32 (Richardson around and along, …)".
std::string method_text(const std::vector<PanelCount>& meshes);

// The mesh size of each count in one direction: 1/count around (`around` true) or along.
std::vector<double> mesh_sizes(const std::vector<PanelCount>& meshes, bool around);

// The error of the finest value from its values on `meshes` (as nested_counts gives them):
// the two parts' shifts summed (the errors around and along add: their mixed term is a few %
// of either, measured), with the parts' margins added in quadrature.
ErrorEstimate combined_error(const std::vector<double>& values,
                             const std::vector<PanelCount>& meshes,
                             const ErrorEstimateOptions& options, const std::string& why);

// The errors of the finest of the coefficients solved on `meshes` (one Coefficients per mesh,
// in nested_counts' order); every one missing with `why` when a direction has no coarser mesh.
struct CoefficientErrors {
  ErrorEstimate cs, cm, cx, cz;
};
CoefficientErrors coefficient_errors(const std::vector<Coefficients>& solved,
                                     const std::vector<PanelCount>& meshes,
                                     const ErrorEstimateOptions& options, const std::string& why);

// The body's own blocks kept for each nested mesh of one vehicle, across the configurations of
// a study: one BodyBlockCache per panel count, since a single cache for every level would
// replace its blocks at each level and never be reused (docs/architecture.md, model/ item 3).
using NestedBodyBlocks = std::map<std::pair<int, int>, std::shared_ptr<BodyBlockCache>>;

// Solves every mesh of nested_counts(finest) through predict() and estimates each
// coefficient's (and, when options.added_mass, each added-mass entry's) error. Throws what
// predict() throws for the finest mesh; a coarser mesh that cannot be solved leaves the errors
// missing with its reason. `kept` (optional, one per vehicle): each level's body blocks are
// taken from and left in it, in place of options.body_block (the same numbers to round-off:
// a kept block was made for the rigidly moved corners, 1e-14 of Cm measured across ranks).
PredictionWithError predict_with_error(const MeshForCount& mesh_for, PanelCount finest,
                                       const Flow& flow, const PredictOptions& options,
                                       const ErrorEstimateOptions& estimate = {},
                                       NestedBodyBlocks* kept = nullptr);

}  // namespace tl::model
