// Writing a VTK XML file the way every scree-postproc output is written: appended raw binary (no
// base64), 64-bit headers, the chosen compression, to "<path>.tmp", flushed, then renamed, so a
// crash never leaves a torn file under the final name.
#pragma once

#include <string>

#include "postproc/vtk_particles.hpp"

class vtkXMLWriter;

namespace scree::postproc {

// `writer` has its input set; errors name `path`.
void write_vtk_xml_atomically(vtkXMLWriter* writer, const std::string& path,
                              VtkCompression compression);

}  // namespace scree::postproc
