// fj_bonds: a bond table from `dump local` of compute flatjoint/local -> a VTK point cloud
// (one point per bond at its interface centre with a vertex cell, every dumped column as a point
// array named as the compute names it: tensile_strength, state, ...; the normal as a vector) and a
// histogram of one column. Reads with post/lib's dump reader (one snapshot in memory; a truncated
// last snapshot is skipped with a warning); writes each output whole or not at all (output.h).
//
//   fj_bonds DUMP [--step N] [--vtk OUT.vtp] [--histogram OUT.csv --column NAME --bins 40]
//            [--centre X,Y,Z] [--compute-id fjl]
//   Defaults name the columns of compute flatjoint/local (src/common/bond_columns.h) of the
//   compute ID: the histogram of the tensile strength c_fjl[15], the centre c_fjl[3..5].
#include <CLI/CLI.hpp>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bond_columns.h"
#include "cli.h"
#include "output.h"
#include "readers.h"
#include "vtp.h"

using fj::post::Snapshot;

namespace {

int column(const Snapshot& s, const std::string& name, const std::string& file) {
  const int i = s.index(name);
  if (i < 0) {
    std::string all;
    for (const auto& n : s.columns) all += " " + n;
    throw std::runtime_error(file + ": no column " + name + " (columns:" + all + ")");
  }
  return i;
}

// The .vtp name of a dump column: the compute's column name (src/common/bond_columns.h:
// "tensile_strength", "state", ...) for c_<ID>[k], else the header's own name; the interface
// radius as "radius_m", as in fjpost's files.
std::string array_name(const std::string& column, const std::string& id) {
  using namespace fj::columns;
  for (int c = 0; c < kCount; ++c)
    if (column == dump_name(id, c)) return c == kRadius ? "radius_m" : kNames[c];
  return column;
}

// One point per bond at its centre, one vertex cell per point (ParaView's default view shows
// them), every column as a named array; the three normal columns, when dumped, as the vector
// `normal` (with `radius_m` ParaView's Glyph filter draws each bond as a disc).
void write_vtk(const Snapshot& s, const std::string& out, int cx, int cy, int cz, const std::string& id) {
  using namespace fj::columns;
  const int nx = s.index(dump_name(id, kNormalX)), ny = s.index(dump_name(id, kNormalY)), nz = s.index(dump_name(id, kNormalZ));
  const bool normal = nx >= 0 && ny >= 0 && nz >= 0;
  vtkNew<vtkPoints> points;
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("normal"), normals->SetNumberOfComponents(3);
  std::vector<vtkNew<vtkDoubleArray>> arrays(s.columns.size());
  for (size_t c = 0; c < s.columns.size(); ++c) arrays[c]->SetName(array_name(s.columns[c], id).c_str());
  for (size_t r = 0; r < s.rows; ++r) {
    const vtkIdType p = points->InsertNextPoint(s.at(r, cx), s.at(r, cy), s.at(r, cz));
    verts->InsertNextCell(1, &p);
    for (size_t c = 0; c < s.columns.size(); ++c) arrays[c]->InsertNextValue(s.at(r, c));
    if (normal) normals->InsertNextTuple3(s.at(r, nx), s.at(r, ny), s.at(r, nz));
  }
  poly->SetPoints(points);
  poly->SetVerts(verts);
  for (size_t c = 0; c < s.columns.size(); ++c)
    if (!normal || (static_cast<int>(c) != nx && static_cast<int>(c) != ny && static_cast<int>(c) != nz))
      poly->GetPointData()->AddArray(arrays[c]);
  if (normal) poly->GetPointData()->AddArray(normals);
  fj::post::write_polydata(out, poly);
}

void write_histogram(const Snapshot& s, const std::string& out, int col, int bins) {
  if (s.rows == 0) throw std::runtime_error("no bonds in the snapshot at step " + std::to_string(s.step));
  double lo = 1e300, hi = -1e300;
  for (size_t r = 0; r < s.rows; ++r) lo = std::min(lo, s.at(r, col)), hi = std::max(hi, s.at(r, col));
  if (hi == lo) hi = lo + std::max(1.0, std::fabs(lo)) * 1e-9;
  std::vector<long> count(bins, 0);
  for (size_t r = 0; r < s.rows; ++r) count[std::min(bins - 1, static_cast<int>((s.at(r, col) - lo) / (hi - lo) * bins))]++;
  fj::post::WholeFile f(out);
  f.print("# %s histogram, step %ld, %zu bonds\nbin_low,bin_high,count,density\n", s.columns[col].c_str(), s.step, s.rows);
  const double w = (hi - lo) / bins;
  for (int b = 0; b < bins; ++b)
    f.print("%.9g,%.9g,%ld,%.9g\n", lo + b * w, lo + (b + 1) * w, count[b], count[b] / (w * static_cast<double>(s.rows)));
  f.commit();
}

// Before any work: outputs that would overwrite the input or each other are refused.
void check_outputs(const std::string& dump, const std::string& vtk, const std::string& hist) {
  if (vtk.empty() && hist.empty()) throw std::runtime_error("nothing to do: give --vtk and/or --histogram");
  for (const std::string& out : {vtk, hist})
    if (!out.empty() && fj::post::same_file(out, dump)) throw std::runtime_error(out + ": would overwrite the input");
  if (!vtk.empty() && !hist.empty() && fj::post::same_file(vtk, hist))
    throw std::runtime_error("--vtk " + vtk + " and --histogram " + hist + " name one file: give two names");
}

// The default columns for compute ID `id`: the tensile strength and the interface centre.
std::string strength_column(const std::string& id) { return fj::columns::dump_name(id, fj::columns::kTensileStrength); }
std::string centre_default(const std::string& id) {
  using namespace fj::columns;
  return dump_name(id, kCentreX) + "," + dump_name(id, kCentreY) + "," + dump_name(id, kCentreZ);
}

std::vector<std::string> centre_columns(const std::string& centre) {
  std::vector<std::string> xyz;
  std::stringstream cs(centre);
  for (std::string t; std::getline(cs, t, ',');) xyz.push_back(t);
  if (xyz.size() != 3) throw std::runtime_error("--centre " + centre + ": needs three column names x,y,z");
  return xyz;
}

}  // namespace

int main(int argc, char** argv) {
  fj::post::ignore_file_size_signal();
  CLI::App app{"fj_bonds: bond table of a flatjoint/local dump -> VTK points and histogram"};
  std::string dump, vtk, hist, compute_id = "fjl";
  std::string col = strength_column(compute_id), centre = centre_default(compute_id);
  long step = -1;
  int bins = 40;
  app.add_option("dump", dump, "LIGGGHTS dump local file")->required()->check(CLI::ExistingFile);
  app.add_option("--step", step, "time step of the snapshot (default: the last)")->check(CLI::NonNegativeNumber);
  app.add_option("--vtk", vtk, "write a VTK XML PolyData file (.vtp)");
  app.add_option("--histogram", hist, "write a histogram CSV of --column");
  app.add_option("--column", col, "column for the histogram")->capture_default_str();
  app.add_option("--bins", bins, "histogram bins")->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--centre", centre, "columns of the interface centre x,y,z")->capture_default_str();
  app.add_option("--compute-id", compute_id, "ID of the compute flatjoint/local: the defaults of --column and --centre")
      ->check(fj::post::cli::identifier())->capture_default_str();
  if (const int status = fj::post::cli::parse(app, argc, argv, "fj_bonds"); status >= 0) return status;
  if (!app.count("--column")) col = strength_column(compute_id);
  if (!app.count("--centre")) centre = centre_default(compute_id);
  try {
    check_outputs(dump, vtk, hist);
    const std::vector<std::string> xyz = centre_columns(centre);
    if (const std::string kind = fj::post::sniff(dump); kind != "dump")
      throw std::runtime_error(dump + ": not a LIGGGHTS dump (" +
                               (kind == "empty" ? "empty file" : "its first line is not 'ITEM: TIMESTEP'") + ")");
    std::vector<std::string> warnings;
    const Snapshot s = fj::post::pick_snapshot(dump, step, warnings);
    for (const auto& w : warnings) std::fprintf(stderr, "fj_bonds: warning: %s\n", w.c_str());
    if (!s.local) throw std::runtime_error(dump + ": a dump of atoms, not of bonds (dump local of compute flatjoint/local)");
    const int ch = hist.empty() ? -1 : column(s, col, dump);  // every column found before anything is written
    const int cx = vtk.empty() ? -1 : column(s, xyz[0], dump), cy = vtk.empty() ? -1 : column(s, xyz[1], dump),
              cz = vtk.empty() ? -1 : column(s, xyz[2], dump);
    if (!vtk.empty()) write_vtk(s, vtk, cx, cy, cz, compute_id);
    if (!hist.empty()) write_histogram(s, hist, ch, bins);
    std::printf("fj_bonds: step %ld, %zu bonds%s%s\n", s.step, s.rows, vtk.empty() ? "" : (", " + vtk).c_str(),
                hist.empty() ? "" : (", " + hist).c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fj_bonds: %s\n", e.what());
    return 1;
  }
  return fj::post::finish("fj_bonds", 0);
}
