// The heave of a floating body released off its equilibrium: from its centre height sampled in
// time, the period of the oscillation and how fast its swings decay. Used by the buoyancy scene
// (dem_buoyancy.cpp); tested on damped oscillations (dem_validation_tests.cpp).
//
// The oscillation is read from its turning points, not from crossings of an equilibrium height,
// because the body's mean height still drifts while it heaves (the water settles around it): a
// turning point counts once the height has come back from its running extreme by more than
// `noise`, so jitter makes none. The period is twice the mean time between turning points; a
// swing is the height change from one turning point to the next, and the decay is the third
// swing over the first (one period later; exp(-2 pi zeta / sqrt(1 - zeta^2)) for a linear
// oscillator of damping ratio zeta).
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace scree::dem_validation {

struct HeaveSample {
  double time;
  double height;  // the body centre's z
};

struct Heave {
  int turning_points = 0;
  double period = NAN;       // s: twice the mean time between turning points (two or more)
  double first_swing = NAN;  // |height change| from the first turning point to the second
  double third_swing = NAN;  // the same from the third to the fourth, one period later
  double decay() const { return third_swing / first_swing; }
};

// The damping ratio of a linear oscillator whose swings shrink to `decay` over one period:
// decay = exp(-2 pi zeta / sqrt(1 - zeta^2)).
inline double damping_ratio_from_decay(double decay) {
  const double logarithm = std::log(1.0 / decay);
  return logarithm / std::sqrt(4.0 * M_PI * M_PI + logarithm * logarithm);
}

inline Heave analyse_heave(const std::vector<HeaveSample>& samples, double noise) {
  Heave heave;
  if (samples.empty()) return heave;
  std::vector<HeaveSample> turns;
  int direction = 0;                      // +1 rising, -1 falling, 0 not yet known
  HeaveSample extreme = samples.front();  // the running extreme in `direction`
  HeaveSample low = samples.front(), high = samples.front();  // before the first direction
  for (const HeaveSample& sample : samples) {
    if (direction == 0) {
      if (sample.height < low.height) low = sample;
      if (sample.height > high.height) high = sample;
      if (sample.height - low.height > noise) {  // rising from the lowest so far
        turns.push_back(low);
        direction = 1;
        extreme = sample;
      } else if (high.height - sample.height > noise) {  // falling from the highest so far
        turns.push_back(high);
        direction = -1;
        extreme = sample;
      }
    } else if ((sample.height - extreme.height) * direction >= 0.0) {
      extreme = sample;  // still going the same way
    } else if ((extreme.height - sample.height) * direction > noise) {
      turns.push_back(extreme);  // came back by more than the noise: a turning point
      direction = -direction;
      extreme = sample;
    }
  }
  heave.turning_points = static_cast<int>(turns.size());
  if (turns.size() >= 2) {
    heave.period =
        2.0 * (turns.back().time - turns.front().time) / static_cast<double>(turns.size() - 1);
  }
  if (turns.size() >= 2) heave.first_swing = std::fabs(turns[1].height - turns[0].height);
  if (turns.size() >= 4) heave.third_swing = std::fabs(turns[3].height - turns[2].height);
  return heave;
}

}  // namespace scree::dem_validation
