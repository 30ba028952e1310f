// PNG plots of body motion (gnuplot, pngcairo): one image with four panels for the given
// bodies, x(t), z(t), the x-z path and the rotation angle(t), one line per body (the legend is
// left out beyond 12 bodies).
#pragma once

#include <string>
#include <vector>

#include "postproc/body_trajectory.hpp"

namespace scree::postproc {

// Throws std::runtime_error with gnuplot's message when gnuplot is missing or fails.
void plot_body_trajectories(const std::string& png_path,
                            const std::vector<BodyTrajectory>& trajectories);

}  // namespace scree::postproc
