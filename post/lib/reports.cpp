// fjpost's dispatch: each input by what it is (a dump of bonds or atoms, a series of its kind) to
// its report (reports_mechanics.cpp, reports_thermal.cpp, reports_bonds.cpp, reports_atoms.cpp),
// and the helpers they share (reports_detail.h).
#include "reports.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <filesystem>
#include <stdexcept>

#include "reports_detail.h"

namespace fs = std::filesystem;

namespace fj::post {

const std::vector<double>& strain_column(const Series& s, const PostOptions& o) {
  return s.column(o.strain == "grip" ? "grip_strain" : "gauge_strain");
}

int required_column(const Snapshot& snap, const std::string& path, const std::string& name, const std::string& hint) {
  const int i = snap.index(name);
  if (i < 0) throw ParseError(path + ":" + std::to_string(snap.first_line) + ": missing column " + name + hint);
  return i;
}

void write_vtp(Outputs& out, const std::string& name, vtkPoints* pts, const std::vector<vtkIntArray*>& ints,
               const std::vector<vtkDoubleArray*>& doubles) {
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  vtkNew<vtkCellArray> verts;  // one vertex cell per point: ParaView's default view shows them
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i) verts->InsertNextCell(1, &i);
  pd->SetVerts(verts);
  for (auto* a : ints) pd->GetPointData()->AddArray(a);
  for (auto* a : doubles) pd->GetPointData()->AddArray(a);
  out.polydata(name, pd);
}

namespace {

// A bond dump X.dump with its series X_series.txt beside it (the WST deck writes wst.dump and
// wst_series.txt): `fjpost wst.dump` analyses both, the series first.
void add_companion_series(std::vector<std::string>& inputs, const std::function<void(const std::string&)>& say) {
  const std::vector<std::string> given = inputs;
  for (const auto& in : given) {
    const fs::path p(in);
    if (p.extension() != ".dump") continue;
    const fs::path series = p.parent_path() / (p.stem().string() + "_series.txt");
    bool listed = false;
    for (const auto& g : inputs) listed = listed || (fs::exists(g) && fs::exists(series) && fs::equivalent(g, series));
    if (!listed && fs::is_regular_file(series)) {
      inputs.insert(inputs.begin(), series.string());
      say(in + ": with its series " + series.string());
    }
  }
}

// The groove and notch of a WST series (`# @notch_tip_x` = the centre, `@notch_tip_y`,
// `@notch_width`, `@groove_width`, `@groove_bottom_y`, `@top_y`) for the crack map of a bond dump
// of the same run, unless --wst-outline gave them.
void take_wst_outline(const Series& s, PostOptions& o) {
  if (o.given.count("--wst-outline")) return;
  for (const char* k : {"notch_tip_x", "notch_tip_y", "notch_width", "groove_width", "groove_bottom_y", "top_y"})
    if (!s.meta.count(k)) return;
  WstOutline& w = o.outline;
  w.set = true;
  w.centre = s.meta.at("notch_tip_x"), w.notch_tip = s.meta.at("notch_tip_y"), w.notch_width = s.meta.at("notch_width");
  w.groove_width = s.meta.at("groove_width"), w.groove_bottom = s.meta.at("groove_bottom_y"), w.top = s.meta.at("top_y");
}

}  // namespace

Report analyse(const std::string& in, PostOptions& o, Outputs& out) {
  const std::string what = sniff(in);
  if (what == "dump") return dump_is_local(in) ? bonds(in, o, out) : atoms(in, o, out);
  if (what == "empty") throw ParseError(in + ": empty file");
  if (what.empty()) throw ParseError(in + ":1: neither a LIGGGHTS dump ('ITEM: TIMESTEP') nor a series table ('# <kind> <columns>')");
  Series s = read_series_segments(in);  // with the segments of a run that went through checkpoints
  if (!o.kind.empty()) s.kind = o.kind;
  if (!o.given.count("--crack-axis") && s.meta.count("crack_axis")) {  // the deck says which axis the crack is normal to
    const int a = static_cast<int>(s.meta.at("crack_axis"));
    if (a >= 0 && a <= 2) o.crack_axis = std::string(1, "xyz"[a]);
  }
  take_wst_outline(s, o);
  const std::string kind = s.kind;
  if (kind.empty()) throw ParseError(in + ": a fix ave/time table does not say which test it is: give --kind tension|cyclic|wst");
  Report r;
  if (kind == "tension") r = tension(s, o, out);
  else if (kind == "cyclic") r = cyclic(s, o, out);
  else if (kind == "wst") r = wst(s, o, out);
  else if (kind == "probe") r = probe(s, out);
  else if (kind == "thermal") r = thermal(s, o, out);
  else if (kind == "shock") r = shock(s, o, out);
  else if (kind == "retained") r = retained(s, o, out);
  else throw ParseError(in + ": a series of kind '" + s.kind + "'; fjpost knows tension, cyclic, wst, probe, thermal (or give --kind)");
  for (const auto& w : s.warnings) r.notes.push_back("warning: " + w);
  return r;
}

std::vector<Report> analyse_inputs(PostOptions& o, Outputs& out, const std::function<void(const std::string&)>& say) {
  for (const auto& in : o.inputs)
    if (fs::equivalent(fs::path(in).parent_path().empty() ? "." : fs::path(in).parent_path(), out.dir()))
      throw std::runtime_error(in + ": lies in the output directory; give another --out");
  add_companion_series(o.inputs, say);
  std::vector<Report> reps;
  // tension series first: their E_ap serves a WST series of the same run
  std::vector<std::string> order;
  // then the other series (a WST series carries the groove and notch of the crack map), then dumps
  for (const auto& in : o.inputs) if (sniff(in) == "tension") order.push_back(in);
  for (const auto& in : o.inputs) if (sniff(in) != "tension" && sniff(in) != "dump") order.push_back(in);
  for (const auto& in : o.inputs) if (sniff(in) == "dump") order.push_back(in);
  for (const auto& in : order) reps.push_back(analyse(in, o, out));
  return reps;
}

}  // namespace fj::post
