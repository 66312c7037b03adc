// fjpost's report of a dump of atoms: displacements of the last snapshot from the first and, per
// sphere, type, radius, temperature and the damage of its bonds (reports.h).
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "bond_columns.h"
#include "reports_detail.h"

namespace fj::post {
// A dump of atoms (dump custom with id x y z): displacements of the last snapshot from the first,
// as a DIC-like map for ParaView (the seed compares crack paths with DIC, Fig. 15).
namespace {

using Damage = std::map<long, std::pair<double, double>>;  // atom id -> failed, all elements of its bonds

// Failed and all elements of each atom's bonds in the last snapshot of a bond dump.
Damage element_damage_by_atom(const std::string& path, const std::string& id, std::vector<std::string>& warnings) {
  const Snapshot last = pick_snapshot(path, -1, warnings);
  namespace bc = columns;
  const auto col = [&](int column) { return required_column(last, path, bc::dump_name(id, column)); };
  const int c1 = col(bc::kTag1), c2 = col(bc::kTag2), ci = col(bc::kIntact), ct = col(bc::kFailedTension),
            cs = col(bc::kFailedShear);
  Damage d;
  for (size_t i = 0; i < last.rows; ++i) {
    const double failed = last.at(i, ct) + last.at(i, cs), all = failed + last.at(i, ci);
    for (int c : {c1, c2}) {
      auto& e = d[static_cast<long>(last.at(i, c))];
      e.first += failed, e.second += all;
    }
  }
  return d;
}

std::array<int, 4> position_columns(const Snapshot& sn, const std::string& path) {
  static const char* names[4] = {"id", "x", "y", "z"};
  std::array<int, 4> c{};
  for (int k = 0; k < 4; ++k) c[k] = required_column(sn, path, names[k], " (dump custom ... id x y z ...)");
  return c;
}

// The atoms of the last snapshot found in the first (by id): positions, ids and displacements.
struct Displacements {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkIntArray> ids;
  vtkNew<vtkDoubleArray> disp, mag;
  std::vector<size_t> rows;  // rows of the last snapshot, in the order of the points
  double max = 0, sum = 0;
};

void displacements(const Snapshot& first, const Snapshot& last, const std::string& path, Displacements& d) {
  const auto c0 = position_columns(first, path);
  std::map<long, std::array<double, 3>> start;
  for (size_t i = 0; i < first.rows; ++i)
    start[static_cast<long>(first.at(i, c0[0]))] = {first.at(i, c0[1]), first.at(i, c0[2]), first.at(i, c0[3])};
  const auto c1 = position_columns(last, path);
  d.ids->SetName("id"), d.disp->SetName("displacement"), d.disp->SetNumberOfComponents(3), d.mag->SetName("displacement_magnitude");
  for (size_t i = 0; i < last.rows; ++i) {
    const auto it = start.find(static_cast<long>(last.at(i, c1[0])));
    if (it == start.end()) continue;
    const double x[3] = {last.at(i, c1[1]), last.at(i, c1[2]), last.at(i, c1[3])};
    const double u[3] = {x[0] - it->second[0], x[1] - it->second[1], x[2] - it->second[2]};
    const double m = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    d.pts->InsertNextPoint(x);
    d.ids->InsertNextValue(static_cast<int>(it->first));
    d.disp->InsertNextTuple(u);
    d.mag->InsertNextValue(m);
    d.max = std::max(d.max, m), d.sum += m;
    d.rows.push_back(i);
  }
}

// What else the dump carries, per sphere of the last snapshot, in the order of the points.
struct Spheres {
  int ctype = -1, crad = -1, ctemp = -1;
  bool with_damage = false;
  vtkNew<vtkIntArray> type;
  vtkNew<vtkDoubleArray> temp, radius, diameter, damage;  // radius_m: Point Gaussian's scale; diameter_m: a Glyph sphere's
  double tmin = 1e300, tmax = -1e300, tsum = 0, dsum = 0;
  long damaged = 0;
};

void sphere_arrays(const Snapshot& last, const std::vector<size_t>& rows, const Damage* dmg, Spheres& s) {
  for (const char* n : {"f_Temp", "Temp", "temperature", "c_Temp"})
    if (s.ctemp < 0) s.ctemp = last.index(n);
  s.ctype = last.index("type"), s.crad = last.index("radius"), s.with_damage = dmg != nullptr;
  s.type->SetName("type"), s.temp->SetName("temperature_K"), s.radius->SetName("radius_m"), s.damage->SetName("damage");
  s.diameter->SetName("diameter_m");
  const int cid = last.index("id");
  for (size_t i : rows) {
    if (s.ctype >= 0) s.type->InsertNextValue(static_cast<int>(last.at(i, s.ctype)));
    if (s.crad >= 0) s.radius->InsertNextValue(last.at(i, s.crad)), s.diameter->InsertNextValue(2 * last.at(i, s.crad));
    if (s.ctemp >= 0) {
      const double t = last.at(i, s.ctemp);
      s.temp->InsertNextValue(t);
      s.tmin = std::min(s.tmin, t), s.tmax = std::max(s.tmax, t), s.tsum += t;
    }
    if (dmg) {
      const auto it = dmg->find(static_cast<long>(last.at(i, cid)));  // failed over all elements of its bonds; 0 without a bond
      const double d = it == dmg->end() || it->second.second == 0 ? 0.0 : it->second.first / it->second.second;
      s.damage->InsertNextValue(d);
      s.dsum += d, s.damaged += d > 0;
    }
  }
}

// The first bond dump among the other inputs: it gives each sphere's damage.
std::string bond_dump_beside(const std::string& path, const PostOptions& o) {
  for (const auto& in : o.inputs)
    if (in != path && sniff(in) == "dump" && dump_is_local(in)) return in;
  return "";
}

void add_sphere_values(const Spheres& s, long matched, const std::string& bond_dump, Report& r) {
  if (s.ctemp >= 0 && matched > 0) {
    r.add("temperature_min_K", s.tmin);
    r.add("temperature_max_K", s.tmax);
    r.add("temperature_mean_K", s.tsum / matched);
  }
  if (s.with_damage) {
    r.count("spheres_damaged", s.damaged);
    r.add("damage_mean", matched ? s.dsum / matched : 0);
    r.notes.push_back("damage per sphere: failed over all elements of its bonds in " + bond_dump);
  }
}

}  // namespace

Report atoms(const std::string& path, const PostOptions& o, Outputs& out) {
  Report r{path, "atoms", {}, {}};
  DumpReader reader(path);
  Snapshot first, snap, last;
  if (!reader.next(first)) reader.fail_no_snapshot();
  position_columns(first, path);
  last = first;
  while (reader.next(snap)) std::swap(snap, last);
  for (const auto& w : reader.warnings()) r.notes.push_back("warning: " + w);
  Displacements d;
  displacements(first, last, path, d);
  const long matched = static_cast<long>(d.rows.size());
  r.count("snapshots", static_cast<long>(reader.snapshots()));
  r.count("first_step", static_cast<long>(first.step));
  r.count("last_step", static_cast<long>(last.step));
  r.count("atoms_matched", matched);
  r.add("max_displacement_m", d.max);
  r.add("mean_displacement_m", matched ? d.sum / matched : 0);
  const std::string bond_dump = bond_dump_beside(path, o);
  Damage dmg;
  if (!bond_dump.empty()) {
    std::vector<std::string> w;
    dmg = element_damage_by_atom(bond_dump, o.compute_id, w);
    for (const auto& x : w) r.notes.push_back("warning: " + x);
  }
  Spheres s;
  sphere_arrays(last, d.rows, bond_dump.empty() ? nullptr : &dmg, s);
  add_sphere_values(s, matched, bond_dump, r);
  std::vector<vtkIntArray*> ints = {d.ids};
  if (s.ctype >= 0) ints.push_back(s.type);
  std::vector<vtkDoubleArray*> doubles = {d.disp, d.mag};
  if (s.crad >= 0) doubles.push_back(s.radius), doubles.push_back(s.diameter);
  if (s.ctemp >= 0) doubles.push_back(s.temp);
  if (s.with_damage) doubles.push_back(s.damage);
  write_vtp(out, "spheres.vtp", d.pts, ints, doubles);
  return r;
}

}  // namespace fj::post
