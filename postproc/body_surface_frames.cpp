#include "postproc/body_surface_frames.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>

#include "postproc/pvd_collection.hpp"
#include "postproc/vtk_conversion.hpp"

namespace scree::postproc {

std::string case_body_surfaces_path(const std::string& case_directory) {
  return (std::filesystem::path(case_directory) / "body_surfaces.vtp").string();
}

BodySurfaces read_body_surfaces(const std::string& path) {
  const std::string fix = " (rerun scree-gencase on the case XML to write it again)";
  if (!std::filesystem::exists(path)) throw std::runtime_error(path + " does not exist" + fix);
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* read = reader->GetOutput();
  if (reader->GetErrorCode() != 0 || read == nullptr || read->GetNumberOfPoints() == 0) {
    throw std::runtime_error(path + " is not a VTK poly data file with points" + fix);
  }
  BodySurfaces surfaces;
  surfaces.source = path;
  surfaces.mesh = vtkSmartPointer<vtkPolyData>::New();
  surfaces.mesh->DeepCopy(read);
  vtkDataArray* body = surfaces.mesh->GetCellData()->GetArray("body");
  if (body == nullptr || body->GetNumberOfComponents() != 1 ||
      body->GetNumberOfTuples() != surfaces.mesh->GetNumberOfCells()) {
    throw std::runtime_error(path + " has no cell array 'body' with one value per cell" + fix);
  }
  const vtkIdType point_count = surfaces.mesh->GetNumberOfPoints();
  surfaces.point_body.assign(static_cast<std::size_t>(point_count), -1);
  auto cell_points = vtkSmartPointer<vtkIdList>::New();
  for (vtkIdType cell = 0; cell < surfaces.mesh->GetNumberOfCells(); ++cell) {
    const double value = body->GetComponent(cell, 0);
    if (!(value >= 0.0) || value != static_cast<double>(static_cast<std::int32_t>(value))) {
      throw std::runtime_error(path + ": cell " + std::to_string(cell) + " has body " +
                               std::to_string(value) + ", not a body index" + fix);
    }
    const auto index = static_cast<std::int32_t>(value);
    surfaces.largest_body = std::max(surfaces.largest_body, index);
    surfaces.mesh->GetCellPoints(cell, cell_points);
    for (vtkIdType k = 0; k < cell_points->GetNumberOfIds(); ++k) {
      std::int32_t& owner = surfaces.point_body[static_cast<std::size_t>(cell_points->GetId(k))];
      if (owner >= 0 && owner != index) {
        throw std::runtime_error(path + ": point " + std::to_string(cell_points->GetId(k)) +
                                 " belongs to bodies " + std::to_string(owner) + " and " +
                                 std::to_string(index) + "; each body needs its own points" + fix);
      }
      owner = index;
    }
  }
  return surfaces;
}

vtkSmartPointer<vtkPolyData> move_body_surfaces(const BodySurfaces& surfaces,
                                                const BodyPoseTable& poses, double time) {
  if (surfaces.largest_body >= 0 &&
      static_cast<std::uint32_t>(surfaces.largest_body) >= poses.body_count) {
    throw std::runtime_error(surfaces.source + " has body " +
                             std::to_string(surfaces.largest_body) + " but " + poses.source +
                             " lists " + std::to_string(poses.body_count) +
                             " bodies: are the case and the run from the same case XML?");
  }
  const std::size_t body_count = static_cast<std::size_t>(surfaces.largest_body + 1);
  std::vector<BodyPose> initial(body_count), current(body_count);
  for (std::uint32_t b = 0; b < body_count; ++b) {
    const auto at_start = pose_at_time(poses, b, 0.0);
    const auto at_time = pose_at_time(poses, b, time);
    if (!at_start) {
      throw std::runtime_error(poses.source + " does not cover t = 0 (first time " +
                               std::to_string(poses.times.empty() ? 0.0 : poses.times.front()) +
                               " s); the surfaces are placed at t = 0");
    }
    if (!at_time) {
      std::ostringstream message;
      message << poses.source << " has no pose at t = " << time << " s (its times are "
              << (poses.times.empty() ? 0.0 : poses.times.front()) << " .. "
              << (poses.times.empty() ? 0.0 : poses.times.back()) << " s)";
      throw std::runtime_error(message.str());
    }
    initial[b] = *at_start;
    current[b] = *at_time;
  }

  const vtkIdType point_count = surfaces.mesh->GetNumberOfPoints();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(point_count);
  auto velocity = vtkSmartPointer<vtkFloatArray>::New();
  velocity->SetName("velocity");
  velocity->SetNumberOfComponents(3);
  velocity->SetNumberOfTuples(point_count);
  auto point_body = vtkSmartPointer<vtkIntArray>::New();
  point_body->SetName("body");
  point_body->SetNumberOfTuples(point_count);
  for (vtkIdType p = 0; p < point_count; ++p) {
    double x0[3];
    surfaces.mesh->GetPoint(p, x0);
    const std::int32_t body = surfaces.point_body[static_cast<std::size_t>(p)];
    point_body->SetValue(p, body);
    if (body < 0) {  // a point no cell uses: left where it is
      points->SetPoint(p, x0);
      velocity->SetTuple3(p, 0, 0, 0);
      continue;
    }
    const BodyPose& start = initial[static_cast<std::size_t>(body)];
    const BodyPose& pose = current[static_cast<std::size_t>(body)];
    const Vector3 arm = rotate(pose.orientation, {x0[0] - start.centre[0], x0[1] - start.centre[1],
                                                  x0[2] - start.centre[2]});
    points->SetPoint(p, pose.centre[0] + arm[0], pose.centre[1] + arm[1], pose.centre[2] + arm[2]);
    const Vector3 spin = cross_product(pose.angular_velocity, arm);
    velocity->SetTuple3(p, pose.velocity[0] + spin[0], pose.velocity[1] + spin[1],
                        pose.velocity[2] + spin[2]);
  }
  auto moved = vtkSmartPointer<vtkPolyData>::New();
  moved->ShallowCopy(surfaces.mesh);  // the cells and the cell array "body"
  moved->SetPoints(points);
  moved->GetPointData()->Initialize();
  moved->GetPointData()->AddArray(point_body);
  moved->GetPointData()->AddArray(velocity);
  auto time_value = vtkSmartPointer<vtkDoubleArray>::New();
  time_value->SetName("TimeValue");
  time_value->InsertNextValue(time);
  auto field_data = vtkSmartPointer<vtkFieldData>::New();
  field_data->AddArray(time_value);
  moved->SetFieldData(field_data);
  return moved;
}

namespace {

// True when `path` exists, is newer than (or as new as) every input, and `listed_time` says the
// old collection had it at `time`.
bool is_up_to_date(const std::filesystem::path& path, const std::vector<std::string>& inputs,
                   const std::map<std::string, double>& listed_times, const std::string& name,
                   double time) {
  const auto listed = listed_times.find(name);
  if (listed == listed_times.end() || listed->second != time) return false;
  std::error_code error;
  const auto written = std::filesystem::last_write_time(path, error);
  if (error) return false;
  for (const std::string& input : inputs) {
    const auto input_time = std::filesystem::last_write_time(input, error);
    if (error || input_time > written) return false;
  }
  return true;
}

}  // namespace

BodySurfaceSeriesReport write_body_surface_series(const BodySurfaces& surfaces,
                                                  const BodyPoseTable& poses,
                                                  const std::vector<BodyFrameTime>& frames,
                                                  const BodySurfaceSeriesOptions& options) {
  BodySurfaceSeriesReport report;
  const std::filesystem::path destination(options.destination);
  report.pvd_path = (destination / (options.base_name + ".pvd")).string();
  std::map<std::string, double> listed_times;
  if (!options.force) {
    for (const PvdEntry& entry : read_pvd(report.pvd_path)) listed_times[entry.file] = entry.time;
  }
  std::vector<PvdEntry> collection;
  for (const BodyFrameTime& frame : frames) {
    const std::string name = vtp_file_name(options.base_name, frame.frame_index);
    if (!options.force &&
        is_up_to_date(destination / name, options.input_paths, listed_times, name, frame.time)) {
      collection.push_back({frame.time, name});
      ++report.up_to_date;
      continue;
    }
    vtkSmartPointer<vtkPolyData> moved;
    try {
      moved = move_body_surfaces(surfaces, poses, frame.time);
    } catch (const std::runtime_error& error) {
      std::ostringstream message;
      message << "frame " << frame.frame_index << " (t = " << frame.time << " s): " << error.what();
      report.skipped.push_back(message.str());
      continue;
    }
    write_poly_data_atomically((destination / name).string(), moved, options.compression);
    collection.push_back({frame.time, name});
    ++report.written;
  }
  write_pvd(report.pvd_path, collection);
  return report;
}

}  // namespace scree::postproc
