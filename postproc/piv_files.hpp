// PIV field files:
//  * .vti (vtkXMLImageDataWriter, appended raw): the window grid as image data whose origin,
//    spacing and direction matrix put it on the plane in world coordinates; point arrays
//    velocity (3D), u, v, vorticity, fluid_fraction, valid; field data TimeValue.
//  * OpenPIV-style text: "# x\ty\tu\tv\tflags\tmask" then tab-separated rows (m, m/s); flags 0
//    (OpenPIV's outlier flag: simulated vectors are not outlier-validated), mask 1 where there
//    is too little fluid (u = v = 0 there, as OpenPIV writes masked vectors).
//  * PIVlab-style CSV: PIVlab's header lines, then "x [m],y [m],u [m/s],v [m/s],Vector type [-],
//    vorticity [1/s]"; vector type 1 valid, 0 masked (u, v, vorticity NaN there).
// Readers for the two text forms return the vectors for piv-compare.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "postproc/piv_field.hpp"
#include "postproc/vtk_particles.hpp"

namespace scree::postproc {

void write_piv_vti(const std::string& path, const PivField& field, VtkCompression compression);
void write_openpiv_text(const std::string& path, const PivField& field);
void write_pivlab_csv(const std::string& path, const PivField& field);

struct PivVectors {
  std::string source;
  std::vector<double> x, y, u, v;
  std::vector<std::uint8_t> valid;
};

// Reads an OpenPIV text file (.txt/.dat/.vec: '#' comments, columns x y u v [flags [mask]]) or
// a PIVlab CSV (.csv: a header line starting with "x"), chosen by the file's content. Lengths
// are multiplied by `length_scale` and velocities by `velocity_scale` (e.g. px -> m).
// Throws std::runtime_error naming the file and line.
PivVectors read_piv_vectors(const std::string& path, double length_scale = 1.0,
                            double velocity_scale = 1.0);

}  // namespace scree::postproc
