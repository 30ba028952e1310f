#include "geometry/grain_size_curve.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace scree::geometry {

namespace {

constexpr double kLn2 = 0.693147180559945309417232121458;

std::string number_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Linear interpolation of y in log x between two points.
double log_interpolation(double x, double x0, double x1, double y0, double y1) {
  const double t = portable_log(x / x0) / portable_log(x1 / x0);
  return y0 + t * (y1 - y0);
}

}  // namespace

double portable_log(double x) {
  if (!(x > 0) || !std::isfinite(x)) throw std::invalid_argument("portable_log: x must be > 0");
  int exponent = 0;
  double mantissa = std::frexp(x, &exponent);  // x = mantissa 2^exponent, mantissa in [0.5, 1)
  if (mantissa < 0.70710678118654752440) {     // keep mantissa in [sqrt(1/2), sqrt(2))
    mantissa *= 2.0;
    exponent -= 1;
  }
  const double t = (mantissa - 1.0) / (mantissa + 1.0);  // |t| < 0.1716
  const double t2 = t * t;
  // atanh t = t (1 + t^2/3 + t^4/5 + ...); t^2 < 0.0295, 13 terms reach below 1e-19.
  double sum = 0.0;
  for (int k = 25; k >= 1; k -= 2) sum = 1.0 / k + t2 * sum;
  return exponent * kLn2 + 2.0 * t * sum;
}

double portable_exp(double x) {
  if (!std::isfinite(x)) throw std::invalid_argument("portable_exp: x must be finite");
  if (x > 700) throw std::invalid_argument("portable_exp: overflow");
  if (x < -700) return 0.0;
  const double k = std::nearbyint(x / kLn2);
  const double r = x - k * kLn2;  // |r| <= 0.35
  // e^r = sum r^n / n!, 22 terms: 0.35^22 / 22! < 1e-30.
  double sum = 1.0;
  for (int n = 22; n >= 1; --n) sum = 1.0 + r * sum / n;
  return std::ldexp(sum, static_cast<int>(k));
}

double portable_cube_root(double x) {
  if (!(x > 0) || !std::isfinite(x)) throw std::invalid_argument("portable_cube_root: x > 0");
  int exponent = 0;
  double mantissa = std::frexp(x, &exponent);  // [0.5, 1)
  while (exponent % 3 != 0) {                  // x = mantissa 2^exponent, exponent = 3 m
    mantissa *= 2.0;
    exponent -= 1;
  }
  // mantissa in [0.5, 4): its cube root is in [0.79, 1.59); Newton from 1.6 decreases to it.
  double y = 1.6;
  for (int step = 0; step < 12; ++step) y -= (y * y * y - mantissa) / (3.0 * y * y);
  return std::ldexp(y, exponent / 3);
}

GrainSizeCurve::GrainSizeCurve(std::vector<GrainSizePoint> points) : points_(std::move(points)) {
  if (points_.size() < 2)
    throw std::invalid_argument("a grain-size curve needs at least two sizes");
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const GrainSizePoint& point = points_[i];
    if (!(point.size > 0) || !std::isfinite(point.size))
      throw std::invalid_argument("grain size " + number_text(point.size) + " is not positive");
    if (!(point.fraction_finer >= 0 && point.fraction_finer <= 1))
      throw std::invalid_argument("fraction finer " + number_text(point.fraction_finer) +
                                  " at size " + number_text(point.size) + " is not in [0, 1]");
    if (i > 0 && !(point.size > points_[i - 1].size))
      throw std::invalid_argument("grain sizes must increase strictly (" +
                                  number_text(points_[i - 1].size) + " then " +
                                  number_text(point.size) + ")");
    if (i > 0 && point.fraction_finer < points_[i - 1].fraction_finer)
      throw std::invalid_argument("the fraction finer decreases at size " +
                                  number_text(point.size) + "; a cumulative curve cannot");
  }
  if (points_.back().fraction_finer != 1.0)
    throw std::invalid_argument(
        "the fraction finer at the largest size must be 100 %: every grain passes the largest "
        "sieve (add a row for it)");
}

double GrainSizeCurve::fraction_finer(double size) const {
  if (size <= points_.front().size)
    return size < points_.front().size ? 0.0 : points_[0].fraction_finer;
  if (size >= points_.back().size) return 1.0;
  const auto upper = std::upper_bound(
      points_.begin(), points_.end(), size,
      [](double value, const GrainSizePoint& point) { return value < point.size; });
  const GrainSizePoint& b = *upper;
  const GrainSizePoint& a = *(upper - 1);
  return log_interpolation(size, a.size, b.size, a.fraction_finer, b.fraction_finer);
}

double GrainSizeCurve::size_at(double fraction) const {
  if (!(fraction > 0 && fraction <= 1))
    throw std::invalid_argument("size_at: the fraction must be in (0, 1]");
  if (fraction <= points_.front().fraction_finer) return points_.front().size;
  for (std::size_t i = 1; i < points_.size(); ++i) {
    const GrainSizePoint& a = points_[i - 1];
    const GrainSizePoint& b = points_[i];
    if (b.fraction_finer < fraction) continue;
    if (b.fraction_finer == a.fraction_finer) return a.size;
    const double t = (fraction - a.fraction_finer) / (b.fraction_finer - a.fraction_finer);
    return a.size * portable_exp(t * portable_log(b.size / a.size));
  }
  return points_.back().size;
}

GrainSizeCurve GrainSizeCurve::truncated_below(double cut) const {
  cut = std::max(cut, smallest_size());
  if (!(cut < largest_size()))
    throw std::invalid_argument("the cut size " + number_text(cut) +
                                " m is not below the largest size " + number_text(largest_size()) +
                                " m of the curve");
  const double removed = fraction_finer(cut);
  const double kept = 1.0 - removed;
  std::vector<GrainSizePoint> points{{cut, 0.0}};
  for (const GrainSizePoint& point : points_) {
    if (point.size <= cut) continue;
    points.push_back(
        {point.size, point.size == largest_size()
                         ? 1.0
                         : std::clamp((point.fraction_finer - removed) / kept, 0.0, 1.0)});
  }
  return GrainSizeCurve(std::move(points));
}

GrainSizeCurve parse_grain_size_csv(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::vector<GrainSizePoint> points;
  bool header_seen = false;
  int line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::string where = source + ":" + std::to_string(line_number) + ": ";
    if (!header_seen) {
      header_seen = true;
      std::string header = line.substr(first);
      header.erase(std::remove(header.begin(), header.end(), ' '), header.end());
      if (header != "size_mm,percent_finer")
        throw std::runtime_error(where +
                                 "the header must be 'size_mm,percent_finer' (sizes in "
                                 "millimetres, cumulative percent by mass), not '" +
                                 line + "'");
      continue;
    }
    const auto comma = line.find(',');
    double size_mm = 0, percent = 0;
    std::size_t used_size = 0, used_percent = 0;
    try {
      if (comma == std::string::npos) throw std::invalid_argument("no comma");
      const std::string size_text = line.substr(0, comma), percent_text = line.substr(comma + 1);
      size_mm = std::stod(size_text, &used_size);
      percent = std::stod(percent_text, &used_percent);
      if (size_text.find_first_not_of(" \t", used_size) != std::string::npos ||
          percent_text.find_first_not_of(" \t", used_percent) != std::string::npos)
        throw std::invalid_argument("trailing text");
    } catch (const std::exception&) {
      throw std::runtime_error(where + "expected 'size_mm,percent_finer' numbers, got '" + line +
                               "'");
    }
    if (!(percent >= 0 && percent <= 100))
      throw std::runtime_error(where + "percent finer " + number_text(percent) +
                               " is not in [0, 100]");
    points.push_back({size_mm * 1e-3, percent / 100.0});
  }
  try {
    return GrainSizeCurve(std::move(points));
  } catch (const std::invalid_argument& error) {
    throw std::runtime_error(source + ": " + error.what());
  }
}

GrainSizeCurve read_grain_size_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the grain-size curve (no such file?)");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_grain_size_csv(text.str(), path);
}

namespace {

void check_range(double d_min, double d_max, int sieve_count, const char* curve) {
  if (!(d_min > 0 && d_max > d_min && std::isfinite(d_max)))
    throw std::invalid_argument(std::string(curve) + ": need 0 < d_min < d_max");
  if (sieve_count < 2 || sieve_count > 1000)
    throw std::invalid_argument(std::string(curve) + ": sieve_count must be in [2, 1000]");
}

// Sizes spaced geometrically from d_min to d_max (the ends exact).
std::vector<double> geometric_sizes(double d_min, double d_max, int count) {
  std::vector<double> sizes(count);
  const double log_ratio = portable_log(d_max / d_min);
  for (int i = 0; i < count; ++i)
    sizes[i] = i == 0           ? d_min
               : i == count - 1 ? d_max
                                : d_min * portable_exp(log_ratio * i / (count - 1));
  return sizes;
}

}  // namespace

GrainSizeCurve fuller_curve(double d_min, double d_max, double exponent, int sieve_count) {
  check_range(d_min, d_max, sieve_count, "Fuller curve");
  if (!(exponent > 0 && exponent <= 5))
    throw std::invalid_argument("Fuller curve: the exponent must be in (0, 5] (0.5 is classic)");
  std::vector<GrainSizePoint> points;
  for (const double size : geometric_sizes(d_min, d_max, sieve_count))
    points.push_back(
        {size, size == d_max ? 1.0 : portable_exp(exponent * portable_log(size / d_max))});
  return GrainSizeCurve(std::move(points));
}

GrainSizeCurve rosin_rammler_curve(double d_min, double d_max, double d63, double exponent,
                                   int sieve_count) {
  check_range(d_min, d_max, sieve_count, "Rosin-Rammler curve");
  if (!(d63 > 0) || !(exponent > 0 && exponent <= 20))
    throw std::invalid_argument("Rosin-Rammler curve: need d63 > 0 and an exponent in (0, 20]");
  const auto raw = [&](double d) {
    return 1.0 - portable_exp(-portable_exp(exponent * portable_log(d / d63)));
  };
  const double low = raw(d_min), high = raw(d_max);
  if (!(high - low > 1e-9))
    throw std::invalid_argument("Rosin-Rammler curve: [d_min, d_max] holds no mass for this d63");
  std::vector<GrainSizePoint> points;
  for (const double size : geometric_sizes(d_min, d_max, sieve_count))
    points.push_back({size, size == d_max ? 1.0 : (raw(size) - low) / (high - low)});
  return GrainSizeCurve(std::move(points));
}

GrainSizeStatistics grain_size_statistics(const GrainSizeCurve& curve) {
  GrainSizeStatistics s;
  s.d10 = curve.size_at(0.10);
  s.d30 = curve.size_at(0.30);
  s.d50 = curve.size_at(0.50);
  s.d60 = curve.size_at(0.60);
  s.d90 = curve.size_at(0.90);
  s.uniformity = s.d60 / s.d10;
  s.curvature = s.d30 * s.d30 / (s.d10 * s.d60);
  return s;
}

std::vector<double> cumulative_mass_at(const std::vector<double>& sizes,
                                       const std::vector<double>& masses,
                                       const std::vector<double>& sieves) {
  if (sizes.size() != masses.size())
    throw std::invalid_argument("cumulative_mass_at: as many masses as sizes");
  double total = 0.0;
  for (const double mass : masses) total += mass;
  std::vector<double> fractions(sieves.size(), 0.0);
  if (!(total > 0)) return fractions;
  for (std::size_t s = 0; s < sieves.size(); ++s) {
    double finer = 0.0;
    for (std::size_t i = 0; i < sizes.size(); ++i)
      if (sizes[i] <= sieves[s]) finer += masses[i];
    fractions[s] = finer / total;
  }
  return fractions;
}

GrainSizeCurve sample_curve(const std::vector<double>& sizes, const std::vector<double>& masses) {
  if (sizes.size() != masses.size() || sizes.empty())
    throw std::invalid_argument("sample_curve: needs pieces, as many masses as sizes");
  std::vector<std::size_t> order(sizes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return sizes[a] < sizes[b]; });
  double total = 0.0;
  for (const double mass : masses) total += mass;
  std::vector<GrainSizePoint> points;
  double finer = 0.0;
  for (const std::size_t i : order) {
    finer += masses[i];
    const double fraction = std::min(1.0, finer / total);
    if (!points.empty() && points.back().size == sizes[i]) {
      points.back().fraction_finer = fraction;
    } else {
      points.push_back({sizes[i], fraction});
    }
  }
  points.back().fraction_finer = 1.0;
  if (points.size() == 1) points.insert(points.begin(), {points[0].size * 0.999, 0.0});
  return GrainSizeCurve(std::move(points));
}

}  // namespace scree::geometry
