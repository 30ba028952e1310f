#include "postproc/piv_files.hpp"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkTypeUInt8Array.h>
#include <vtkXMLImageDataWriter.h>

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "postproc/vtk_xml_output.hpp"
#include "solver/io/atomic_file.hpp"

namespace scree::postproc {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

vtkSmartPointer<vtkDoubleArray> scalar_array(const char* name, const std::vector<double>& values) {
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
    array->SetValue(static_cast<vtkIdType>(i), values[i]);
  return array;
}

}  // namespace

void write_piv_vti(const std::string& path, const PivField& field, VtkCompression compression) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(static_cast<int>(field.columns), static_cast<int>(field.rows), 1);
  image->SetSpacing(field.spacing, field.spacing, field.spacing);
  const std::array<double, 3> first = field.centre(0, 0);
  image->SetOrigin(first[0], first[1], first[2]);
  // Columns of the direction matrix: e1, e2, n (VTK >= 9 writes it as "Direction").
  double direction[9] = {field.e1[0],     field.e2[0], field.normal[0], field.e1[1],    field.e2[1],
                         field.normal[1], field.e1[2], field.e2[2],     field.normal[2]};
  image->SetDirectionMatrix(direction);

  const std::size_t windows = field.x.size();
  std::vector<double> u(windows), v(windows), vorticity(windows);
  auto velocity = vtkSmartPointer<vtkDoubleArray>::New();
  velocity->SetName("velocity");
  velocity->SetNumberOfComponents(3);
  velocity->SetNumberOfTuples(static_cast<vtkIdType>(windows));
  auto valid = vtkSmartPointer<vtkTypeUInt8Array>::New();
  valid->SetName("valid");
  valid->SetNumberOfValues(static_cast<vtkIdType>(windows));
  for (std::size_t w = 0; w < windows; ++w) {
    const bool ok = field.valid[w] != 0;
    u[w] = ok ? field.u[w] : kNaN;
    v[w] = ok ? field.v[w] : kNaN;
    vorticity[w] = field.vorticity_valid[w] ? field.vorticity[w] : kNaN;
    for (int c = 0; c < 3; ++c)
      velocity->SetComponent(static_cast<vtkIdType>(w), c, ok ? field.velocity[w][c] : kNaN);
    valid->SetValue(static_cast<vtkIdType>(w), field.valid[w]);
  }
  vtkPointData* point_data = image->GetPointData();
  point_data->AddArray(velocity);
  point_data->AddArray(scalar_array("u", u));
  point_data->AddArray(scalar_array("v", v));
  point_data->AddArray(scalar_array("vorticity", vorticity));
  point_data->AddArray(scalar_array("fluid_fraction", field.fluid_fraction));
  point_data->AddArray(valid);
  point_data->SetActiveVectors("velocity");
  auto time_value = vtkSmartPointer<vtkDoubleArray>::New();
  time_value->SetName("TimeValue");
  time_value->InsertNextValue(field.time);
  image->GetFieldData()->AddArray(time_value);

  auto writer = vtkSmartPointer<vtkXMLImageDataWriter>::New();
  writer->SetInputData(image);
  write_vtk_xml_atomically(writer, path, compression);
}

void write_openpiv_text(const std::string& path, const PivField& field) {
  std::ostringstream text;
  text << "# x\ty\tu\tv\tflags\tmask\n" << std::setprecision(9);
  for (std::size_t w = 0; w < field.x.size(); ++w) {
    const bool ok = field.valid[w] != 0;
    text << field.x[w] << '\t' << field.y[w] << '\t' << (ok ? field.u[w] : 0.0) << '\t'
         << (ok ? field.v[w] : 0.0) << '\t' << 0 << '\t' << (ok ? 0 : 1) << '\n';
  }
  io::write_file_atomically(path, text.str());
}

void write_pivlab_csv(const std::string& path, const PivField& field) {
  std::ostringstream text;
  text << "PIVlab by W.Th. & E.J.S., ASCII chart output - written by scree-postproc piv\n"
       << "FRAME: time " << std::setprecision(9) << field.time
       << " s, conversion factor xy (px -> m): 1, conversion factor uv (px/frame -> m/s): 1\n"
       << "x [m],y [m],u [m/s],v [m/s],Vector type [-],vorticity [1/s]\n";
  for (std::size_t w = 0; w < field.x.size(); ++w) {
    const bool ok = field.valid[w] != 0;
    text << field.x[w] << ',' << field.y[w] << ',';
    if (ok)
      text << field.u[w] << ',' << field.v[w];
    else
      text << "NaN,NaN";
    text << ',' << (ok ? 1 : 0) << ',';
    if (field.vorticity_valid[w])
      text << field.vorticity[w];
    else
      text << "NaN";
    text << '\n';
  }
  io::write_file_atomically(path, text.str());
}

PivVectors read_piv_vectors(const std::string& path, double length_scale, double velocity_scale) {
  const std::string content = io::read_whole_file(path);
  PivVectors vectors;
  vectors.source = path;
  std::istringstream lines(content);
  std::string line;
  int line_number = 0;
  // PIVlab: comma-separated after a header line starting with "x"; OpenPIV: whitespace.
  const bool is_pivlab =
      content.find("x [") != std::string::npos && content.find(',') != std::string::npos;
  bool in_data = !is_pivlab;
  while (std::getline(lines, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!in_data) {
      if (line[0] == 'x') in_data = true;
      continue;
    }
    std::vector<double> numbers;
    if (is_pivlab) {
      std::stringstream cells(line);
      for (std::string cell; std::getline(cells, cell, ',');) {
        if (cell == "NaN" || cell == "nan")
          numbers.push_back(kNaN);
        else
          numbers.push_back(std::strtod(cell.c_str(), nullptr));
      }
    } else {
      std::istringstream cells(line);
      for (std::string cell; cells >> cell;) {
        char* end = nullptr;
        const double value = std::strtod(cell.c_str(), &end);
        if (end == cell.c_str()) {
          throw std::runtime_error(path + ":" + std::to_string(line_number) + ": '" + cell +
                                   "' is not a number");
        }
        numbers.push_back(value);
      }
    }
    if (numbers.size() < 4) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) +
                               ": expected at least x y u v");
    }
    bool valid = !std::isnan(numbers[2]) && !std::isnan(numbers[3]);
    if (is_pivlab && numbers.size() >= 5) valid = valid && numbers[4] == 1.0;
    if (!is_pivlab && numbers.size() >= 6) valid = valid && numbers[5] == 0.0;  // mask
    vectors.x.push_back(numbers[0] * length_scale);
    vectors.y.push_back(numbers[1] * length_scale);
    vectors.u.push_back(valid ? numbers[2] * velocity_scale : 0.0);
    vectors.v.push_back(valid ? numbers[3] * velocity_scale : 0.0);
    vectors.valid.push_back(valid ? 1 : 0);
  }
  if (vectors.x.empty()) throw std::runtime_error("'" + path + "' holds no PIV vectors");
  return vectors;
}

}  // namespace scree::postproc
