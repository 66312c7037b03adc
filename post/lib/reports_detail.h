// Helpers shared by fjpost's report files (reports_*.cpp); not part of the library's interface.
#pragma once

#include <string>
#include <vector>

#include "readers.h"
#include "report.h"
#include "reports.h"

class vtkDataArray;
class vtkIntArray;
class vtkDoubleArray;
class vtkPoints;

namespace fj::post {

inline const auto num = report_number;

// The strain column --strain names: gauge_strain or grip_strain.
const std::vector<double>& strain_column(const Series& s, const PostOptions& o);

// The index of column `name` in a dump snapshot, or ParseError "PATH:LINE: missing column NAME HINT".
int required_column(const Snapshot& snap, const std::string& path, const std::string& name, const std::string& hint = "");

// Points with integer and double arrays (in that order) as VTK XML PolyData with one vertex cell
// per point, written whole or not at all.
void write_vtp(Outputs& out, const std::string& name, vtkPoints* pts, const std::vector<vtkIntArray*>& ints,
               const std::vector<vtkDoubleArray*>& doubles);

}  // namespace fj::post
