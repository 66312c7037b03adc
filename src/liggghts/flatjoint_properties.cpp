#include "flatjoint_properties.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "atom.h"
#include "fix_property_global.h"
#include "flatjoint_messages.h"
#include "fnv1a.h"
#include "modify.h"

using namespace LAMMPS_NS;

namespace fjl {

namespace {

constexpr const char* kCaller = "pair_style gran ... cohesion flatjoint";

const char* style_word(fj::Style s) {
  return s == fj::Style::kPerTypePair ? "peratomtypepair"
         : s == fj::Style::kPerType   ? "peratomtype"
         : s == fj::Style::kScalar    ? "scalar"
                                      : "vector";
}

// The property/global fix that gives `name` (LIGGGHTS refuses a second one with the same name).
FixPropertyGlobal* find_fix(LAMMPS* lmp, const char* name) {
  for (int k = 0; k < lmp->modify->nfix; ++k) {
    Fix* f = lmp->modify->fix[k];
    if (strcmp(f->style, "property/global") != 0) continue;
    FixPropertyGlobal* p = static_cast<FixPropertyGlobal*>(f);
    for (const char* style : {"scalar", "vector", "peratomtype", "peratomtypepair"})
      if (p->check_fix(name, style, 0, 0, kCaller, false)) return p;
  }
  return nullptr;
}

[[noreturn]] void missing(LAMMPS* lmp, const fj::PropertySpec& s, int n) {
  refuse(lmp, std::string(kCaller) + ": missing property " + s.name + " (fix ID all property/global " + s.name +
                  " peratomtypepair " + std::to_string(n) + " <" + std::to_string(n * n) + " values>)");
}

void read_pair_property(LAMMPS* lmp, const fj::PropertySpec& s, DeckProperties& d) {
  LawTable& laws = d.laws;
  const int n = laws.ntypes();
  FixPropertyGlobal* p = find_fix(lmp, s.name);
  if (p) d.given_globals[s.name] = true;
  if (!p && s.required) missing(lmp, s, n);
  if (p && !p->check_fix(s.name, "peratomtypepair", n, n, kCaller, false))
    refuse(lmp, std::string(kCaller) + ": property " + s.name + " must be peratomtypepair with " +
                    std::to_string(n) + " x " + std::to_string(n) + " values");
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= n; ++j) {
      const double v = p ? p->compute_array(i - 1, j - 1) : s.fallback;
      if (p && v != p->compute_array(j - 1, i - 1))
        refuse(lmp, std::string(kCaller) + ": property " + s.name + " is not symmetric: types " + std::to_string(i) +
                        " " + std::to_string(j) + " give " + num(v) + " and " + num(p->compute_array(j - 1, i - 1)));
      laws.at(i, j).m.*(s.field) = v;
    }
}

void read_type_property(LAMMPS* lmp, const fj::PropertySpec& s, DeckProperties& d) {
  const int n = lmp->atom->ntypes;
  FixPropertyGlobal* p = find_fix(lmp, s.name);
  if (!p) return;  // not used by this deck
  if (!p->check_fix(s.name, "peratomtype", n, 0, kCaller, false))
    refuse(lmp, std::string(kCaller) + ": property " + s.name + " must be peratomtype with " + std::to_string(n) +
                    " values (fix ID all property/global " + s.name + " peratomtype <one per atom type>)");
  std::vector<double>& v = d.per_type[s.name];
  v.assign(n + 1, 0.0);
  for (int t = 1; t <= n; ++t) {
    v[t] = p->compute_vector(t - 1);
    const std::string why = fj::check_value(s, v[t]);
    if (!why.empty()) refuse(lmp, std::string(kCaller) + ": " + why + " (atom type " + std::to_string(t) + ")");
  }
}

void read_setting(LAMMPS* lmp, const fj::PropertySpec& s, DeckProperties& d) {
  fj::Settings& settings = d.settings;
  FixPropertyGlobal* p = find_fix(lmp, s.name);
  if (!p) return;  // the default
  d.given_globals[s.name] = true;
  std::vector<double> values;
  if (s.style == fj::Style::kScalar && p->check_fix(s.name, "scalar", 0, 0, kCaller, false)) {
    values.push_back(p->compute_scalar());
  } else if (s.style == fj::Style::kVector && p->check_fix(s.name, "vector", 1, 0, kCaller, false)) {
    for (int k = 0; k < p->size_vector; ++k) values.push_back(p->compute_vector(k));
  } else {
    refuse(lmp, std::string(kCaller) + ": property " + s.name + " must be given as " + style_word(s.style) +
                    " (fix ID all property/global " + s.name + " " + style_word(s.style) + " ...)");
  }
  const std::string why = fj::apply_setting(s, values, settings);
  if (!why.empty()) refuse(lmp, std::string(kCaller) + ": " + why);
}

// Where the values of a property/global fix start: after NAME STYLE, and after the column count of
// the matrix styles (LIGGGHTS' fix_property_global.cpp).
int first_value(const char* style) {
  for (const char* matrix : {"peratomtypepair", "atomtypepair", "matrix"})
    if (strcmp(style, matrix) == 0) return 6;
  return 5;
}

// "value 3 of 4 (types 1 2)" for a per-type-pair property, "value 2 of 3" otherwise.
std::string value_place(const fj::PropertySpec& s, int k, int count, int columns) {
  std::string where = "value " + std::to_string(k + 1) + " of " + std::to_string(count);
  if (s.style == fj::Style::kPerTypePair && columns > 0)
    where += " (types " + std::to_string(k / columns + 1) + " " + std::to_string(k % columns + 1) + ")";
  else if (s.style == fj::Style::kPerType)
    where += " (atom type " + std::to_string(k + 1) + ")";
  return where;
}

}  // namespace

void check_property_global(LAMMPS* lmp, int narg, char** arg, const char* style) {
  if (narg < 5 || strncmp(arg[3], "flatjoint", 9) != 0) return;
  const std::string command = std::string("fix ") + arg[0] + " " + arg[1] + " " + style + " " + arg[3];
  if (strcmp(style, "property/global") != 0)
    refuse(lmp, command + ": flat-joint properties are read from fix property/global only; give 'fix " + arg[0] + " " +
                    arg[1] + " property/global " + arg[3] + " ...'");
  const fj::PropertySpec* s = fj::find_property(arg[3]);
  if (!s)
    refuse(lmp, command + ": no flat-joint property is called " + arg[3] + "; did you mean " +
                    fj::closest_property(arg[3]).name + "? (liggghts-fj -h lists them, docs/cohesion_flatjoint.md)");
  const int first = first_value(arg[4]);
  double columns = 0;
  if (first == 6 && narg > 5 && (!parse_number(arg[5], columns) || columns != std::floor(columns) || columns < 1 || columns > 1e4))
    refuse(lmp, command + " " + arg[4] + ": the number of types '" + arg[5] + "': allowed a whole number in 1..10000");
  const int count = narg - first;
  for (int k = 0; k < count; ++k) {
    double v = 0;
    if (!parse_number(arg[first + k], v))
      refuse(lmp, command + ": '" + arg[first + k] + "' (" + value_place(*s, k, count, static_cast<int>(columns)) +
                      ") is not a finite number; allowed " + fj::allowed_text(*s) +
                      (std::string(s->unit) == "-" ? "" : std::string(" ") + s->unit));
  }
}

double LawTable::max_gap() const {
  double g = 0;
  for (const Law& l : laws_) g = std::max(g, l.m.gap);
  return g;
}

double LawTable::max_modulus() const {
  double e = 0;
  for (const Law& l : laws_) e = std::max(e, l.m.emod);
  return e;
}

DeckProperties read_properties(LAMMPS* lmp) {
  DeckProperties d;
  d.laws = LawTable(lmp->atom->ntypes);
  for (const fj::PropertySpec& s : fj::properties()) {
    if (s.style == fj::Style::kPerTypePair) read_pair_property(lmp, s, d);
    else if (s.style == fj::Style::kPerType) read_type_property(lmp, s, d);
    else read_setting(lmp, s, d);
  }
  for (const fj::PropertySpec& s : fj::properties())  // properties that only make sense together
    if (s.needs && d.given(s.name) && !d.given(s.needs))
      refuse(lmp, std::string(kCaller) + ": property " + s.name + " needs " + s.needs + " (docs/cohesion_flatjoint.md)");
  const int n = d.laws.ntypes();
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= n; ++j) {
      Law& law = d.laws.at(i, j);
      const std::string why = fj::check(law.m);
      if (!why.empty())
        refuse(lmp, std::string(kCaller) + ": " + why + " (atom types " + std::to_string(i) + " " + std::to_string(j) + ")");
      law.tan_phi = fj::tan_friction_angle(law.m);
    }
  return d;
}

double property_signature(LAMMPS* lmp, const DeckProperties& p) {
  const int nr = p.settings.rings, nal = p.settings.sectors;
  std::uint64_t h = fj::fnv1a(&nr, sizeof nr);
  h = fj::fnv1a(&nal, sizeof nal, h);
  for (const Law& l : p.laws.all()) h = fj::fnv1a(&l.m, sizeof l.m, h);
  auto add = [&h](double v) { h = fj::fnv1a(&v, sizeof v, h); };
  for (int k = 0; k < lmp->modify->nfix; ++k) {
    Fix* f = lmp->modify->fix[k];
    if (strcmp(f->style, "property/global") != 0) continue;
    h = fj::fnv1a(f->id, strlen(f->id) + 1, h);
    if (f->scalar_flag) add(f->compute_scalar());
    if (f->vector_flag)
      for (int i = 0; i < f->size_vector; ++i) add(f->compute_vector(i));
    if (f->array_flag)
      for (int i = 0; i < f->size_array_rows; ++i)
        for (int j = 0; j < f->size_array_cols; ++j) add(f->compute_array(i, j));
  }
  return fj::signature52(h);
}

}  // namespace fjl
