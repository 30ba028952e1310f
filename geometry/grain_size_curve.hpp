// A grain-size curve (granulometric curve): the cumulative fraction by mass of material finer
// than a size, P(d), at a list of sieve sizes, and what is read off it (D10 ... D90, Cu, Cc).
//
// Between two sieve sizes the curve is interpolated linearly in log d (the semi-logarithmic
// plot of soil mechanics, e.g. ASTM D6913 / ISO 17892-4, where D-values are read on that
// scale): within a sieve interval the mass is spread uniformly in log d.
//
// Sources of a curve:
//   * a CSV of size_mm,percent_finer rows ('#' comments, a header line), as in
//     ../shared/reference/grain_size; sizes strictly increasing, percent non-decreasing, the last
//     100 (everything passes the largest sieve);
//   * Fuller-Thompson: P(d) = (d / d_max)^n (Fuller & Thompson 1907, "The laws of proportioning
//     concrete", Trans. ASCE 59; n = 0.5 is the classic maximum-density grading), for d in
//     [d_min, d_max];
//   * Rosin-Rammler (Weibull): P(d) = 1 - exp(-(d / d63)^n) (Rosin & Rammler 1933, "The laws
//     governing the fineness of powdered coal", J. Inst. Fuel 7), truncated to [d_min, d_max]
//     and renormalized so that P(d_max) = 1.
// The parametric curves are tabulated at `sieve_count` sizes spaced geometrically between d_min
// and d_max (exact values there, log-linear between).
//
// Portability: log d is computed with portable_log (only +, -, *, /), so that the sizes drawn
// from a curve are the same on every machine.
#pragma once

#include <string>
#include <vector>

namespace scree::geometry {

struct GrainSizePoint {
  double size = 0.0;            ///< m
  double fraction_finer = 0.0;  ///< in [0, 1]
};

class GrainSizeCurve {
 public:
  GrainSizeCurve() = default;
  /// Throws std::invalid_argument when sizes are not positive and strictly increasing, the
  /// fractions not in [0, 1] and non-decreasing, fewer than two points, or the last not 1.
  explicit GrainSizeCurve(std::vector<GrainSizePoint> points);

  const std::vector<GrainSizePoint>& points() const { return points_; }
  double smallest_size() const { return points_.front().size; }
  double largest_size() const { return points_.back().size; }

  /// P(d): 0 below the first size when its fraction is 0 (else that fraction), 1 above the last.
  double fraction_finer(double size) const;
  /// D_p: the size at which P reaches `fraction` (in (0, 1]); the first size where P is flat.
  double size_at(double fraction) const;

  /// The part of the curve above `cut` (clamped to the curve's range), renormalized:
  /// P'(d) = (P(d) - P(cut)) / (1 - P(cut)); the first point is `cut` with 0.
  GrainSizeCurve truncated_below(double cut) const;

 private:
  std::vector<GrainSizePoint> points_;
};

/// Reads a size_mm,percent_finer CSV. Throws std::runtime_error naming the file and line.
GrainSizeCurve read_grain_size_csv(const std::string& path);
GrainSizeCurve parse_grain_size_csv(const std::string& text, const std::string& source);

GrainSizeCurve fuller_curve(double d_min, double d_max, double exponent, int sieve_count = 13);
GrainSizeCurve rosin_rammler_curve(double d_min, double d_max, double d63, double exponent,
                                   int sieve_count = 13);

/// The characteristic sizes of a curve and its uniformity and curvature coefficients:
/// Cu = D60 / D10, Cc = D30^2 / (D10 D60) (e.g. ASTM D2487).
struct GrainSizeStatistics {
  double d10 = 0, d30 = 0, d50 = 0, d60 = 0, d90 = 0;
  double uniformity = 0;  ///< Cu
  double curvature = 0;   ///< Cc
};
GrainSizeStatistics grain_size_statistics(const GrainSizeCurve& curve);

/// The cumulative mass curve of a sample (sizes and masses of its pieces) at the sieve sizes
/// `sieves`: the fraction of the total mass in pieces of size <= each sieve.
std::vector<double> cumulative_mass_at(const std::vector<double>& sizes,
                                       const std::vector<double>& masses,
                                       const std::vector<double>& sieves);

/// The sample's own curve: pieces sorted by size, P at each piece's size = the mass fraction
/// of pieces not larger (for D-values of what was drawn).
GrainSizeCurve sample_curve(const std::vector<double>& sizes, const std::vector<double>& masses);

/// ln x for x > 0 with +, -, *, / only: x = m 2^e (frexp, exact), ln x = e ln 2 + 2 atanh(t),
/// t = (m - 1)/(m + 1), atanh by its series to full double precision. Agrees with std::log to
/// a few ulp and is the same on every IEEE 754 machine.
double portable_log(double x);
/// e^x with +, -, *, / only: x = k ln 2 + r (|r| <= ln2 / 2), e^r by its Taylor series,
/// scaled by 2^k (ldexp, exact). Agrees with std::exp to a few ulp.
double portable_exp(double x);
/// x^(1/3) for x > 0 by Newton's iteration from above (monotone), a fixed number of steps after
/// an exact power-of-two range reduction: basic operations only.
double portable_cube_root(double x);

}  // namespace scree::geometry
