// Meshes coarser around and along through predict(), and Richardson's error of the finest per direction.
#include "model/prediction/discretization_error.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include "common/number_format.hpp"

namespace tl::model {
namespace {

// The count nearest to `exact` with the parity of `like` (a tie goes to the finer count).
int same_parity_near(double exact, int like) {
  const int n = static_cast<int>(std::lround(exact));
  if ((n - like) % 2 == 0) return n;
  return (exact >= n) ? n + 1 : n - 1;
}

std::string count_text(PanelCount c) {
  return std::to_string(c.around) + "x" + std::to_string(c.along);
}

// Below this a change is round-off, not discretization: the coefficients are O(1e-3 .. 1) and
// a dense LU solve keeps them to ~1e-13; an added-mass entry is judged on its matrix's scale.
constexpr double kRoundOff = 1e-11;

// The observed order from three values on meshes of sizes h1 < h2 < h3, for refinement ratios
// that need not be equal (Celik et al. 2008, J. Fluids Eng. 130, 078001, eqs. 3-4): the fixed
// point of p = ln(|e32/e21|) / ln r21 + ln((r21^p − 1)/(r32^p − 1)) / ln r21 for monotone
// changes (e21 and e32 of one sign).
double observed_order(double e21, double e32, double r21, double r32) {
  const double ratio = std::abs(e32 / e21);
  double p = std::log(ratio) / std::log(r21);
  for (int i = 0; i < 200; ++i) {
    if (!(p > 0.0) || !std::isfinite(p)) break;
    const double next =
        (std::log(ratio) + std::log((std::pow(r21, p) - 1.0) / (std::pow(r32, p) - 1.0))) /
        std::log(r21);
    if (std::abs(next - p) < 1e-10) return next;
    p = next;
  }
  return p;
}

// Which of the two refinements a coarser mesh belongs to (the other count is the finest's).
bool is_around(PanelCount c, PanelCount finest) {
  return c.along == finest.along && c.around < finest.around;
}
bool is_along(PanelCount c, PanelCount finest) {
  return c.around == finest.around && c.along < finest.along;
}

}  // namespace

std::vector<PanelCount> nested_counts(PanelCount finest, const ErrorEstimateOptions& options,
                                      std::string* why) {
  std::vector<PanelCount> out{finest};
  if (!options.estimate) {
    if (why) *why = "not estimated (asked for the one mesh only)";
    return out;
  }
  bool both = true;  // each direction has at least one coarser mesh
  for (const bool around : {true, false}) {
    const int n = around ? finest.around : finest.along;
    const int least = around ? options.min_around : options.min_along;
    int previous = n, added = 0;
    for (double factor : around ? options.around_factors : options.along_factors) {
      const int m = same_parity_near(n / factor, n);
      PanelCount c = finest;
      (around ? c.around : c.along) = m;
      if (m < least) {
        if (why && why->empty())
          *why = "a mesh " + format_significant(factor, 3) + " times coarser " +
                 (around ? "around" : "along") + " than " + count_text(finest) +
                 " would have " + count_text(c) + " panels, below the " +
                 std::to_string(options.min_around) + "x" + std::to_string(options.min_along) +
                 " the estimate needs";
        break;
      }
      if (m >= previous) break;  // no refinement left at this count
      out.push_back(c);
      previous = m;
      ++added;
    }
    both = both && added > 0;
  }
  if (!both) out.resize(1);  // one direction unseen: nothing to estimate, nothing to solve
  return out;
}

ErrorEstimate richardson_error(const std::vector<double>& f, const std::vector<double>& h,
                               const ErrorEstimateOptions& o) {
  ErrorEstimate out;
  if (f.size() < 2 || f.size() != h.size()) {
    out.why = "one mesh only: the panel count is too small for a coarser mesh";
    return out;
  }
  for (double v : f)
    if (!std::isfinite(v)) {
      out.why = "a mesh gave a value that is not finite";
      return out;
    }
  const double e21 = f[1] - f[0];
  const double r21 = h[1] / h[0];
  double scale = 1.0;
  for (double v : f) scale = std::max(scale, std::abs(v));
  const double floor = kRoundOff * scale;
  if (f.size() == 2) {
    // Two meshes cannot show the order: the formal one is assumed, with Roache's larger factor
    // for an order that was not verified.
    out.error = std::abs(e21) <= floor
                    ? std::abs(e21)
                    : o.safety_two * std::abs(e21) / (std::pow(r21, o.formal_order) - 1.0);
    return out;
  }
  const double e32 = f[2] - f[1];
  const double r32 = h[2] / h[1];
  if (std::abs(e21) <= floor && std::abs(e32) <= floor) {
    out.error = std::max(std::abs(e21), std::abs(e32));  // converged to round-off
    return out;
  }
  if (e21 * e32 < 0.0) {
    out.why = "the three meshes oscillate (" + format_significant(f[2], 6) + ", " +
              format_significant(f[1], 6) + ", " + format_significant(f[0], 6) +
              "), not yet converging monotonically";
    return out;
  }
  if (std::abs(e21) >= std::abs(e32) || e21 == 0.0) {
    out.why = "the change does not shrink on refinement (" + format_significant(std::abs(e32), 3) +
              " then " + format_significant(std::abs(e21), 3) + ")";
    return out;
  }
  const double p = observed_order(e21, e32, r21, r32);
  out.order = p;
  if (!(p >= o.min_order && p <= o.max_order)) {
    out.why = "the observed order " + format_significant(p, 3) + " lies outside " +
              format_significant(o.min_order, 2) + " .. " + format_significant(o.max_order, 2) +
              ": the meshes are not in the asymptotic range";
    return out;
  }
  // The coarser meshes' higher-order terms move the observed order off the formal one, and the
  // converged value lies between the two extrapolations (measured on the sphere against refined
  // meshes: docs/biem.md). Their middle is the shift; the error covers both, and never less
  // than Roache's margin for three meshes beyond the shift.
  const double formal = e21 / (std::pow(r21, o.formal_order) - 1.0);
  const double observed = e21 / (std::pow(r21, p) - 1.0);
  out.shift = 0.5 * (formal + observed);
  const double margin =
      std::max(0.5 * std::abs(formal - observed), (o.safety_three - 1.0) * std::abs(out.shift));
  out.error = std::abs(out.shift) + margin;
  return out;
}

ErrorEstimate direction_error(const std::vector<double>& f, const std::vector<double>& h,
                              const ErrorEstimateOptions& o) {
  ErrorEstimate out = richardson_error(f, h, o);
  const bool finite = std::all_of(f.begin(), f.end(), [](double v) { return std::isfinite(v); });
  if (out.error || f.size() != 3 || !finite) return out;
  // No order seen in this direction (its coarser meshes are pre-asymptotic): bounded as two
  // meshes would be, on whichever coarser mesh moved the value most, and not extrapolated.
  double bound = 0.0;
  for (std::size_t k = 1; k < f.size(); ++k)
    bound = std::max(bound, o.safety_two * std::abs(f[k] - f[0]) /
                                (std::pow(h[k] / h[0], o.formal_order) - 1.0));
  return ErrorEstimate{bound, std::nullopt, "", 0.0, std::nullopt, std::nullopt};
}

std::vector<double> mesh_sizes(const std::vector<PanelCount>& meshes, bool around) {
  std::vector<double> h;
  for (const PanelCount& c : meshes) h.push_back(1.0 / (around ? c.around : c.along));
  return h;
}

ErrorEstimate combined_error(const std::vector<double>& values,
                             const std::vector<PanelCount>& meshes,
                             const ErrorEstimateOptions& options, const std::string& why) {
  ErrorEstimate out;
  if (values.size() != meshes.size() || meshes.size() < 3) {
    out.why = why.empty() ? "too few meshes were solved for an estimate" : why;
    return out;
  }
  ErrorEstimate part[2];
  for (const bool around : {true, false}) {
    std::vector<PanelCount> counts{meshes.front()};
    std::vector<double> f{values.front()};
    for (std::size_t k = 1; k < meshes.size(); ++k)
      if (around ? is_around(meshes[k], meshes.front()) : is_along(meshes[k], meshes.front())) {
        counts.push_back(meshes[k]);
        f.push_back(values[k]);
      }
    if (counts.size() < 2) {
      out.why = why.empty() ? std::string("no coarser mesh ") + (around ? "around" : "along") : why;
      return out;
    }
    part[around ? 0 : 1] = direction_error(f, mesh_sizes(counts, around), options);
    if (!part[around ? 0 : 1].error) {
      out.why = part[around ? 0 : 1].why;
      return out;
    }
  }
  const ErrorEstimate& a = part[0];
  const ErrorEstimate& b = part[1];
  // The parts add; their margins are independent and add in quadrature.
  out.shift = a.shift + b.shift;
  const double margin =
      std::hypot(*a.error - std::abs(a.shift), *b.error - std::abs(b.shift));
  out.error = std::max(std::abs(out.shift) + margin,
                       options.relative_resolution * std::abs(values.front()));
  out.order = *a.error >= *b.error ? a.order : b.order;
  out.around = a.error;
  out.along = b.error;
  return out;
}

CoefficientErrors coefficient_errors(const std::vector<Coefficients>& solved,
                                     const std::vector<PanelCount>& meshes,
                                     const ErrorEstimateOptions& options, const std::string& why) {
  auto estimate_of = [&](double Coefficients::*field) {
    std::vector<double> f;
    for (const Coefficients& c : solved) f.push_back(c.*field);
    return combined_error(f, meshes, options, why);
  };
  return {estimate_of(&Coefficients::cs), estimate_of(&Coefficients::cm),
          estimate_of(&Coefficients::cx), estimate_of(&Coefficients::cz)};
}

std::string method_text(const std::vector<PanelCount>& meshes) {
  std::string method = std::to_string(meshes.size()) + (meshes.size() == 1 ? " mesh " : " meshes ");
  method.append(count_text(meshes.front()));
  for (const bool around : {true, false}) {
    bool first = true;
    for (std::size_t k = 1; k < meshes.size(); ++k) {
      if (!(around ? is_around(meshes[k], meshes.front()) : is_along(meshes[k], meshes.front())))
        continue;
      method.append(first ? (around ? "; around " : "; along ") : ", ");
      method.append(count_text(meshes[k]));
      first = false;
    }
  }
  method.append(meshes.size() >= 3 ? " (Richardson around and along, observed orders checked)"
                                   : " (no estimate)");
  return method;
}

PredictionWithError predict_with_error(const MeshForCount& mesh_for, PanelCount finest,
                                       const Flow& flow, const PredictOptions& options,
                                       const ErrorEstimateOptions& estimate,
                                       NestedBodyBlocks* kept) {
  PredictionWithError out;
  std::string why_fewer;
  out.meshes = nested_counts(finest, estimate, &why_fewer);
  std::vector<Prediction> solved;
  std::string why_missing;
  const auto options_at = [&](PanelCount c) {
    if (!kept) return options;
    PredictOptions at = options;
    auto& blocks = (*kept)[{c.around, c.along}];
    if (!blocks) blocks = std::make_shared<BodyBlockCache>();
    at.body_block = blocks;
    return at;
  };
  for (std::size_t k = 0; k < out.meshes.size(); ++k) {
    const PanelCount c = out.meshes[k];
    if (k == 0) {
      // The reported one: its errors stand.
      solved.push_back(predict(mesh_for(c), flow, options_at(c)));
      continue;
    }
    try {
      solved.push_back(predict(mesh_for(c), flow, options_at(c)));
    } catch (const std::exception& e) {
      why_missing = "the coarser mesh " + count_text(c) + " could not be solved: " + e.what();
      out.meshes.resize(k);
      break;
    }
  }
  out.finest = solved.front();
  if (why_missing.empty()) why_missing = why_fewer;
  for (const Prediction& p : solved) {
    out.coefficients_on.push_back(p.coefficients);
    out.added_mass_on.push_back(p.added_mass);
  }
  const CoefficientErrors errors =
      coefficient_errors(out.coefficients_on, out.meshes, estimate, why_missing);
  out.cs = errors.cs;
  out.cm = errors.cm;
  out.cx = errors.cx;
  out.cz = errors.cz;
  if (options.added_mass && solved.size() >= 3) {
    // An entry is judged against its matrix's scale: the off-diagonal terms that vanish by
    // symmetry are round-off there, not something to extrapolate.
    const double scale = out.finest.added_mass.cwiseAbs().maxCoeff();
    const double unit = scale > 0.0 ? scale : 1.0;
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) {
        std::vector<double> f;
        for (const Matrix6& m : out.added_mass_on) f.push_back(m(r, c) / unit);
        const ErrorEstimate e = combined_error(f, out.meshes, estimate, why_missing);
        if (e.error) out.added_mass_error(r, c) = *e.error * unit;
      }
  }
  out.method = method_text(out.meshes);
  return out;
}

}  // namespace tl::model
