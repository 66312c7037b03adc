// VTK XML PolyData files written whole or not at all (header-only: only the tools that link VTK
// include it). The writer renders into memory; the bytes go to disk through WholeFile
// (output.h), whose checks VTK's own file output lacks (it reports success on a full disk).
#pragma once

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <string>

#include "output.h"

namespace fj::post {

inline void write_polydata(const std::string& path, vtkPolyData* data) {
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetWriteToOutputString(true);
  writer->SetInputData(data);
  if (writer->Write() != 1) throw WriteError(path + ": the VTK writer failed; nothing written");
  write_file(path, writer->GetOutputString());
}

}  // namespace fj::post
