#include "postproc/vtk_xml_output.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <vtkXMLWriter.h>

#include <cstdio>
#include <stdexcept>

namespace scree::postproc {

void write_vtk_xml_atomically(vtkXMLWriter* writer, const std::string& path,
                              VtkCompression compression) {
  const std::string temporary_path = path + ".tmp";
  writer->SetFileName(temporary_path.c_str());
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();  // raw binary, no base64
  writer->SetHeaderTypeToUInt64();  // arrays above 4 GiB
  switch (compression) {
    case VtkCompression::none:
      writer->SetCompressorTypeToNone();
      break;
    case VtkCompression::zlib:
      writer->SetCompressorTypeToZLib();
      break;
    case VtkCompression::lz4:
      writer->SetCompressorTypeToLZ4();
      break;
  }
  if (writer->Write() != 1 || writer->GetErrorCode() != 0) {
    std::remove(temporary_path.c_str());
    throw std::runtime_error("cannot write '" + path +
                             "' (VTK writer failed: check free disk space and permissions)");
  }
  // Flush to disk before the rename, so that a crash never leaves a torn file.
  const int descriptor = ::open(temporary_path.c_str(), O_RDONLY);
  if (descriptor >= 0) {
    ::fsync(descriptor);
    ::close(descriptor);
  }
  if (std::rename(temporary_path.c_str(), path.c_str()) != 0) {
    std::remove(temporary_path.c_str());
    throw std::runtime_error("cannot rename '" + temporary_path + "' to '" + path + "'");
  }
}

}  // namespace scree::postproc
