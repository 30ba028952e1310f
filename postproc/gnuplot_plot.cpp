#include "postproc/gnuplot_plot.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "solver/io/atomic_file.hpp"

namespace scree::postproc {

std::string gnuplot_quoted(const std::string& text) {
  std::string quoted = "'";
  for (char character : text) {
    if (character == '\'')
      quoted += "''";  // gnuplot: '' inside single quotes
    else
      quoted += character;
  }
  return quoted + "'";
}

void run_gnuplot(const std::string& script, const std::string& scratch_prefix) {
  const std::string script_path = scratch_prefix + ".gnuplot";
  const std::string log_path = scratch_prefix + ".gnuplot.log";
  io::write_file_atomically(script_path, script);
  const std::string command = "gnuplot '" + script_path + "' > '" + log_path + "' 2>&1";
  const int status = std::system(command.c_str());
  std::string log;
  try {
    log = io::read_whole_file(log_path);
  } catch (const std::exception&) {
  }
  std::remove(script_path.c_str());
  std::remove(log_path.c_str());
  if (status != 0) {
    throw std::runtime_error("gnuplot failed (install gnuplot-nox: scripts/install-deps.sh): " +
                             log);
  }
}

void run_gnuplot_with_data(const std::string& script, const std::string& scratch_prefix,
                           const std::string& data_path) {
  try {
    run_gnuplot(script, scratch_prefix);
  } catch (...) {
    std::remove(data_path.c_str());
    throw;
  }
  std::remove(data_path.c_str());
}

}  // namespace scree::postproc
