// PNG plots through gnuplot (Debian's gnuplot-nox, pngcairo terminal): the script goes to a
// temporary file next to the image and gnuplot is run on it.
#pragma once

#include <string>

namespace scree::postproc {

// Runs `script` (which must `set output` itself). Throws std::runtime_error with gnuplot's
// message when gnuplot is missing or fails.
void run_gnuplot(const std::string& script, const std::string& scratch_prefix);

// run_gnuplot, then removes `data_path` (the data file the script plots), also when it fails.
void run_gnuplot_with_data(const std::string& script, const std::string& scratch_prefix,
                           const std::string& data_path);

// Quotes a path for a gnuplot string literal.
std::string gnuplot_quoted(const std::string& text);

}  // namespace scree::postproc
