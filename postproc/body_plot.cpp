#include "postproc/body_plot.hpp"

#include <iomanip>
#include <sstream>

#include "postproc/gnuplot_plot.hpp"
#include "solver/io/atomic_file.hpp"

namespace scree::postproc {

void plot_body_trajectories(const std::string& png_path,
                            const std::vector<BodyTrajectory>& trajectories) {
  // One data block per body (gnuplot's `index`), columns time x z rotation_angle_deg.
  const std::string data_path = png_path + ".data";
  std::ostringstream data;
  data << std::setprecision(9);
  for (const BodyTrajectory& trajectory : trajectories) {
    data << "# body " << trajectory.body << "\n";
    for (const BodyTrajectorySample& sample : trajectory.samples) {
      data << sample.time << ' ' << sample.pose.centre[0] << ' ' << sample.pose.centre[2] << ' '
           << sample.rotation_angle_degrees << '\n';
    }
    data << "\n\n";
  }
  io::write_file_atomically(data_path, data.str());

  const bool legend = trajectories.size() <= 12;
  // `plot` over every body's block with the given columns.
  const auto plot_all = [&](const std::string& columns) {
    std::ostringstream clause;
    clause << "plot ";
    for (std::size_t b = 0; b < trajectories.size(); ++b) {
      const BodyTrajectory& trajectory = trajectories[b];
      const std::string title = "body " + std::to_string(trajectory.body) +
                                (trajectory.name.empty() ? "" : " " + trajectory.name);
      clause << (b ? ", " : "") << gnuplot_quoted(data_path) << " index " << b << " using "
             << columns << " with lines lw 2 title " << gnuplot_quoted(title);
    }
    return clause.str() + "\n";
  };
  std::ostringstream script;
  script << "set terminal pngcairo size 1100,760 font 'sans,9'\n"
         << "set output " << gnuplot_quoted(png_path) << "\n"
         << "set grid\n"
         << (legend ? "set key outside right top\n" : "unset key\n")
         << "set multiplot layout 2,2 title 'body trajectories'\n"
         << "set title 'x of the centre'\nset xlabel 'time (s)'\nset ylabel 'x (m)'\n"
         << plot_all("1:2")
         << "set title 'z of the centre'\nset xlabel 'time (s)'\nset ylabel 'z (m)'\n"
         << plot_all("1:3")
         << "set title 'path in the x-z plane'\nset xlabel 'x (m)'\nset ylabel 'z (m)'\n"
         << plot_all("2:3") << "set title 'rotation angle since t = 0'\nset xlabel 'time (s)'\n"
         << "set ylabel 'angle (degrees)'\n"
         << plot_all("1:4") << "unset multiplot\n";
  run_gnuplot_with_data(script.str(), png_path, data_path);
}

}  // namespace scree::postproc
