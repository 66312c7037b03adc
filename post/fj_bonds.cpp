// fj_bonds: a bond table from `dump local` of compute flatjoint/local -> a VTK point cloud
// (one point per bond at its interface centre, every dumped column as a point array) and a
// histogram of one column. Streams the dump; writes each output whole or not at all.
//
//   fj_bonds DUMP [--step N] [--vtk OUT.vtp] [--histogram OUT.csv --column NAME --bins 40]
//            [--centre X,Y,Z]   (column names of the interface centre; default c_fjl[3..5])
#include <CLI/CLI.hpp>

#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

struct Snapshot {
  long step = -1;
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
};

[[noreturn]] void fail(const std::string& file, long line, const std::string& what) {
  throw std::runtime_error(file + ":" + std::to_string(line) + ": " + what);
}

// Reads the snapshot at `want` (or the last complete one when want < 0).
Snapshot read_dump_local(const std::string& file, long want) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot open");
  Snapshot best, cur;
  std::string line;
  long ln = 0, expected = 0;
  bool in_entries = false, any = false;
  auto finish = [&]() {
    if (cur.step < 0) return;
    if (static_cast<long>(cur.rows.size()) != expected)
      fail(file, ln, "snapshot at step " + std::to_string(cur.step) + " has " + std::to_string(cur.rows.size()) +
                         " entries, its header says " + std::to_string(expected) + " (truncated file?)");
    if (want < 0 || cur.step == want) best = cur;
  };
  while (std::getline(in, line)) {
    ++ln;
    if (line.rfind("ITEM: TIMESTEP", 0) == 0) {
      finish();
      in_entries = false;
      cur = Snapshot();
      if (!std::getline(in, line)) fail(file, ln, "missing step after ITEM: TIMESTEP");
      ++ln;
      cur.step = std::stol(line);
      if (any && best.step >= 0 && want < 0 && cur.step < best.step)
        fail(file, ln, "time steps go backwards (" + std::to_string(best.step) + " then " + line + ")");
      any = true;
    } else if (line.rfind("ITEM: NUMBER OF ENTRIES", 0) == 0) {
      if (!std::getline(in, line)) fail(file, ln, "missing entry count");
      ++ln;
      expected = std::stol(line);
    } else if (line.rfind("ITEM: ENTRIES", 0) == 0) {
      std::istringstream s(line.substr(13));
      std::string name;
      while (s >> name) cur.names.push_back(name);
      in_entries = true;
    } else if (line.rfind("ITEM:", 0) == 0) {
      in_entries = false;
    } else if (in_entries) {
      std::istringstream s(line);
      std::vector<double> row;
      double v;
      while (s >> v) row.push_back(v);
      if (row.size() != cur.names.size())
        fail(file, ln, "entry has " + std::to_string(row.size()) + " values, header names " +
                           std::to_string(cur.names.size()));
      cur.rows.push_back(std::move(row));
    }
  }
  if (!any) throw std::runtime_error(file + ": not a LIGGGHTS dump (no ITEM: TIMESTEP)");
  finish();
  if (best.step < 0) throw std::runtime_error(file + ": no snapshot at step " + std::to_string(want));
  return best;
}

int column(const Snapshot& s, const std::string& name, const std::string& file) {
  auto it = std::find(s.names.begin(), s.names.end(), name);
  if (it == s.names.end()) {
    std::string all;
    for (const auto& n : s.names) all += " " + n;
    throw std::runtime_error(file + ": no column " + name + " (columns:" + all + ")");
  }
  return static_cast<int>(it - s.names.begin());
}

void commit(const std::string& part, const std::string& out) {
  if (std::rename(part.c_str(), out.c_str()) != 0) throw std::runtime_error(out + ": cannot write");
}

void write_vtk(const Snapshot& s, const std::string& out, int cx, int cy, int cz) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkPolyData> poly;
  std::vector<vtkNew<vtkDoubleArray>> arrays(s.names.size());
  for (size_t c = 0; c < s.names.size(); ++c) arrays[c]->SetName(s.names[c].c_str());
  for (const auto& r : s.rows) {
    points->InsertNextPoint(r[cx], r[cy], r[cz]);
    for (size_t c = 0; c < r.size(); ++c) arrays[c]->InsertNextValue(r[c]);
  }
  poly->SetPoints(points);
  for (auto& a : arrays) poly->GetPointData()->AddArray(a);
  vtkNew<vtkXMLPolyDataWriter> w;
  const std::string part = out + ".part";
  w->SetFileName(part.c_str());
  w->SetInputData(poly);
  if (w->Write() != 1) throw std::runtime_error(out + ": VTK writer failed");
  commit(part, out);
}

void write_histogram(const Snapshot& s, const std::string& out, int col, int bins) {
  double lo = 1e300, hi = -1e300;
  for (const auto& r : s.rows) {
    lo = std::min(lo, r[col]);
    hi = std::max(hi, r[col]);
  }
  if (s.rows.empty()) throw std::runtime_error("no bonds in the snapshot");
  if (hi == lo) hi = lo + std::max(1.0, std::fabs(lo)) * 1e-9;
  std::vector<long> count(bins, 0);
  for (const auto& r : s.rows) count[std::min(bins - 1, static_cast<int>((r[col] - lo) / (hi - lo) * bins))]++;
  const std::string part = out + ".part";
  FILE* f = fopen(part.c_str(), "w");
  if (!f) throw std::runtime_error(out + ": cannot write");
  fprintf(f, "# %s histogram, step %ld, %zu bonds\nbin_low,bin_high,count,density\n", s.names[col].c_str(), s.step,
          s.rows.size());
  const double w = (hi - lo) / bins;
  for (int b = 0; b < bins; ++b)
    fprintf(f, "%.9g,%.9g,%ld,%.9g\n", lo + b * w, lo + (b + 1) * w, count[b],
            count[b] / (w * static_cast<double>(s.rows.size())));
  if (fclose(f) != 0) throw std::runtime_error(out + ": write failed");
  commit(part, out);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fj_bonds: bond table of a flatjoint/local dump -> VTK points and histogram"};
  std::string dump, vtk, hist, col = "c_fjl[15]", centre = "c_fjl[3],c_fjl[4],c_fjl[5]";
  long step = -1;
  int bins = 40;
  app.add_option("dump", dump, "LIGGGHTS dump local file")->required()->check(CLI::ExistingFile);
  app.add_option("--step", step, "time step of the snapshot (default: the last)");
  app.add_option("--vtk", vtk, "write a VTK XML PolyData file (.vtp)");
  app.add_option("--histogram", hist, "write a histogram CSV of --column");
  app.add_option("--column", col, "column for the histogram")->capture_default_str();
  app.add_option("--bins", bins, "histogram bins")->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--centre", centre, "columns of the interface centre x,y,z")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    if (vtk.empty() && hist.empty()) throw std::runtime_error("nothing to do: give --vtk and/or --histogram");
    for (const std::string& out : {vtk, hist})
      if (!out.empty() && out == dump) throw std::runtime_error(out + ": would overwrite the input");
    const Snapshot s = read_dump_local(dump, step);
    std::vector<std::string> xyz;
    std::stringstream cs(centre);
    for (std::string t; std::getline(cs, t, ',');) xyz.push_back(t);
    if (xyz.size() != 3) throw std::runtime_error("--centre needs three column names");
    if (!vtk.empty()) write_vtk(s, vtk, column(s, xyz[0], dump), column(s, xyz[1], dump), column(s, xyz[2], dump));
    if (!hist.empty()) write_histogram(s, hist, column(s, col, dump), bins);
    printf("fj_bonds: step %ld, %zu bonds%s%s\n", s.step, s.rows.size(), vtk.empty() ? "" : (", " + vtk).c_str(),
           hist.empty() ? "" : (", " + hist).c_str());
  } catch (const std::exception& e) {
    fprintf(stderr, "fj_bonds: %s\n", e.what());
    return 1;
  }
  return 0;
}
