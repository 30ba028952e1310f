// The subcommands of scree-postproc: each takes the arguments after its name and returns the
// process exit status (0 success, 1 some frames skipped or a failure, 2 bad usage via
// std::invalid_argument).
#pragma once

#include <string>
#include <vector>

namespace scree::postproc {

int run_vtk_command(const std::vector<std::string>& arguments);
int run_probe_command(const std::vector<std::string>& arguments);
int run_probe_compare_command(const std::vector<std::string>& arguments);
int run_piv_command(const std::vector<std::string>& arguments);
int run_piv_compare_command(const std::vector<std::string>& arguments);
int run_bodies_command(const std::vector<std::string>& arguments);

}  // namespace scree::postproc
