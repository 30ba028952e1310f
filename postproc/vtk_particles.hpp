// Particles of one frame as VTK poly data (one vertex cell per particle) and its .vtp file,
// written with vtkXMLPolyDataWriter in appended raw binary (no base64), optionally compressed.
#pragma once

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>
#include <vector>

#include "postproc/particle_view.hpp"

namespace scree::postproc {

enum class VtkCompression { none, zlib, lz4 };

// "none" | "zlib" | "lz4"; throws std::invalid_argument otherwise.
VtkCompression parse_vtk_compression(const std::string& text);

// Point arrays: velocity (float x3), density, pressure (float; those the frame has), type
// (uint8: 0 fluid, 1 boundary, 2 body), body_id (int32, -1 for non-body particles), id (uint32).
// Field data TimeValue (s, what ParaView shows) and step. `selection` lists the particles to
// keep; when `keep_all` the selection is ignored and the frame's arrays are used without copies
// (the view must then outlive the poly data).
vtkSmartPointer<vtkPolyData> make_particle_poly_data(const ParticleView& particles,
                                                     const std::vector<std::uint32_t>& selection,
                                                     bool keep_all, double time,
                                                     std::uint64_t step);

// Adds the point array "material" (int32: an index into `material_names`, -1 for particles with
// no material) and the field-data string array "material_names" (ParaView shows it in the
// information panel). Throws std::invalid_argument when `material_index` does not have one value
// per point or an index is out of range.
void add_material_arrays(vtkPolyData* poly_data, const std::vector<std::int32_t>& material_index,
                         const std::vector<std::string>& material_names);

// Writes `poly_data` to `path` atomically (to path.tmp, fsync, rename). Throws
// std::runtime_error naming the file on failure; a previous file at `path` is kept.
void write_poly_data_atomically(const std::string& path, vtkPolyData* poly_data,
                                VtkCompression compression);

}  // namespace scree::postproc
