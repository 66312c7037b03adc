#include "properties.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "layout.h"

namespace fj {

namespace {

constexpr Bound none() { return Bound{}; }
constexpr Bound above(double v) { return Bound{true, v, false}; }
constexpr Bound at_least(double v) { return Bound{true, v, true}; }
constexpr Bound below(double v) { return Bound{true, v, false}; }
constexpr Bound at_most(double v) { return Bound{true, v, true}; }

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

bool within(const PropertySpec& s, double v) {
  if (!std::isfinite(v)) return false;
  if (s.integer && v != std::floor(v)) return false;
  if (s.lower.present && (s.lower.inclusive ? v < s.lower.value : v <= s.lower.value)) return false;
  if (s.upper.present && (s.upper.inclusive ? v > s.upper.value : v >= s.upper.value)) return false;
  return true;
}

bool two_sided(const PropertySpec& s) { return s.lower.present && s.upper.present; }

}  // namespace

double tan_friction_angle(const Material& m) {
  constexpr double kPi = 3.14159265358979323846;
  return std::tan(m.friction_angle * kPi / 180.0);
}

const std::vector<PropertySpec>& properties() {
  using M = Material;
  static const std::vector<PropertySpec> table = {
      // Potyondy 2012 "emod" method: k_n = E*/(R1 + R2), k_s = k_n / K*
      {"flatjointYoungsModulus", Style::kPerTypePair, 1, "E* (`fj_emod`)", "Pa", true, 0, above(0), none(), false,
       "local Young's modulus of the bond", &M::emod},
      {"flatjointStiffnessRatio", Style::kPerTypePair, 1, "K* = k_n/k_s (`fj_kratio`)", "-", true, 0, above(0),
       none(), false, "normal to shear stiffness ratio", &M::kratio},
      {"flatjointTensileStrength", Style::kPerTypePair, 1, "t^loc (`fj_ten`)", "Pa", true, 0, at_least(0), none(),
       false, "local tensile strength of an element", &M::tensile},
      {"flatjointCohesion", Style::kPerTypePair, 1, "c^loc (`fj_coh`)", "Pa", true, 0, at_least(0), none(), false,
       "local cohesion of an element", &M::cohesion},
      {"flatjointFrictionAngle", Style::kPerTypePair, 1, "phi^loc (`fj_fa`)", "degrees", true, 0, at_least(0),
       below(90), false, "local friction angle of the Mohr-Coulomb envelope", &M::friction_angle},
      {"flatjointFriction", Style::kPerTypePair, 1, "mu (`fj_fric`)", "-", true, 0, at_least(0), none(), false,
       "residual friction coefficient of failed, closed elements", &M::friction},
      {"flatjointInstallGap", Style::kPerTypePair, 1, "g_i", "m", true, 0, at_least(0), none(), false,
       "pairs whose surface gap is within it are bonded at the first run", &M::gap},
      {"flatjointRadiusMultiplier", Style::kPerTypePair, 1, "lambda (`fj_rmul`)", "-", false, 1, above(0), none(),
       false, "interface radius R_b = lambda min(R1, R2)", &M::radius_multiplier},
      {"flatjointElements", Style::kVector, 2, "N_r N_alpha (`fj_nr`, `fj_nal`)", "-", false, 2, at_least(1),
       none(), true, "rings x sectors of the interface", nullptr},
      {"flatjointTimestepFraction", Style::kScalar, 1, "-", "-", false, 1, above(0), at_most(4), false,
       "accepted time step / critical time step (> 1 warns)", nullptr},
      {"flatjointExactSums", Style::kScalar, 1, "-", "-", false, 1, at_least(0), at_most(1), true,
       "order-independent force sums and exact continuation of runs", nullptr},
      // thermal strain alpha (T - T_ref) of each sphere and of its half of every bond (law/thermal.h)
      {"flatjointThermalExpansion", Style::kPerType, 1, "alpha", "1/K", false, 0, above(-1e-3), below(1e-3), false,
       "linear thermal expansion coefficient of the atom type", nullptr, "flatjointReferenceTemperature"},
      {"flatjointReferenceTemperature", Style::kScalar, 1, "T_ref", "K", false, 0, above(0), none(), false,
       "temperature at which the data file's radii hold (bonds installed there are stress-free)", nullptr,
       "flatjointThermalExpansion"},
      // heat flow k a_e (T2 - T1) / L through each conducting element (conduction.h)
      {"flatjointThermalConductivity", Style::kPerTypePair, 1, "k", "W/(m K)", false, 0, at_least(0), none(), false,
       "thermal conductivity of the bond's elements", &M::conductivity, nullptr, "fix flatjoint/conduction"},
      // softening elements: a traction-separation law in opening with a fracture energy (law/softening.h)
      {"flatjointFractureEnergy", Style::kPerTypePair, 1, "G_I", "J/m^2", false, 0, at_least(0), none(), false,
       "mode I fracture energy of an element; 0: brittle elements (PFC's flat joint)", &M::fracture_energy,
       "flatjointShearFractureEnergy"},
      {"flatjointShearFractureEnergy", Style::kPerTypePair, 1, "G_II", "J/m^2", false, 0, at_least(0), none(), false,
       "mode II fracture energy of an element (shear at zero normal stress)", &M::shear_fracture_energy,
       "flatjointFractureEnergy"},
      {"flatjointSoftening", Style::kPerTypePair, 1, "-", "-", false, 1, at_least(1), at_most(2), true,
       "shape of the softening law: 1 linear, 2 exponential", &M::softening, "flatjointFractureEnergy"},
      {"flatjointModeMixExponent", Style::kPerTypePair, 1, "eta", "-", false, 1, above(0), at_most(10), false,
       "Benzeggagh-Kenane exponent of the mixed-mode fracture energy", &M::mode_mix_exponent,
       "flatjointFractureEnergy"},
  };
  return table;
}

const PropertySpec* find_property(const std::string& name) {
  for (const PropertySpec& s : properties())
    if (name == s.name) return &s;
  return nullptr;
}

namespace {
// Levenshtein distance of a and b, case-insensitive.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      const std::size_t next = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = row[j];
      row[j] = next;
    }
  }
  return row[b.size()];
}
}  // namespace

const PropertySpec& closest_property(const std::string& name) {
  const PropertySpec* best = &properties().front();
  std::size_t best_distance = edit_distance(name, best->name);
  for (const PropertySpec& s : properties()) {
    const std::size_t d = edit_distance(name, s.name);
    if (d < best_distance) best = &s, best_distance = d;
  }
  return *best;
}

std::string allowed_text(const PropertySpec& s) {
  if (s.style == Style::kVector && std::string(s.name) == "flatjointElements")
    return "N_r 1.." + std::to_string(Layout::kMaxRings) + ", N_alpha 1.." + std::to_string(Layout::kMaxSectors) +
           ", N_r x N_alpha <= " + std::to_string(Layout::kMaxElements);
  if (s.integer && two_sided(s) && s.upper.value - s.lower.value == 1 && s.lower.inclusive && s.upper.inclusive)
    return fmt(s.lower.value) + " or " + fmt(s.upper.value);
  if (two_sided(s))
    return std::string(s.lower.inclusive ? "[" : "(") + fmt(s.lower.value) + ", " + fmt(s.upper.value) +
           (s.upper.inclusive ? "]" : ")");
  if (s.lower.present) return std::string(s.lower.inclusive ? ">= " : "> ") + fmt(s.lower.value);
  if (s.upper.present) return std::string(s.upper.inclusive ? "<= " : "< ") + fmt(s.upper.value);
  return "any";
}

std::string default_text(const PropertySpec& s) {
  if (s.required) return "required";
  if (s.needed_by) return std::string("none; ") + s.needed_by + " needs it";
  if (s.needs && s.style == Style::kScalar) return std::string("with ") + s.needs;
  if (s.needs && s.style == Style::kPerType) return "none";
  if (s.style == Style::kVector && std::string(s.name) == "flatjointElements") {
    const Settings d;
    return std::to_string(d.rings) + " " + std::to_string(d.sectors);
  }
  return fmt(s.fallback);
}

std::string check_value(const PropertySpec& s, double v) {
  if (within(s, v)) return "";
  const std::string unit = std::string(s.unit) == "-" ? "" : std::string(" ") + s.unit;
  if (two_sided(s)) return std::string(s.name) + " " + fmt(v) + ": allowed " + allowed_text(s) + unit;
  return std::string(s.name) + " " + fmt(v) + ": must be " + allowed_text(s);
}

std::string check(const Material& m) {
  for (const PropertySpec& s : properties()) {
    if (!s.field) continue;
    const std::string why = check_value(s, m.*(s.field));
    if (!why.empty()) return why;
  }
  if ((m.fracture_energy > 0) != (m.shear_fracture_energy > 0))
    return "flatjointFractureEnergy " + fmt(m.fracture_energy) + " with flatjointShearFractureEnergy " +
           fmt(m.shear_fracture_energy) + ": give both > 0 (softening elements) or both 0 (brittle elements)";
  return "";
}

std::string apply_setting(const PropertySpec& spec, const std::vector<double>& values, Settings& settings) {
  const std::string name = spec.name;
  if (static_cast<int>(values.size()) != spec.count)
    return name + ": " + std::to_string(spec.count) + " value" + (spec.count > 1 ? "s" : "") + " expected (" +
           std::to_string(values.size()) + " given)";
  if (name == "flatjointElements") {
    if (values[0] != std::floor(values[0]) || values[1] != std::floor(values[1]))
      return name + " " + fmt(values[0]) + " " + fmt(values[1]) + ": must be integers, " + allowed_text(spec);
    const std::string why = Layout::check(static_cast<int>(values[0]), static_cast<int>(values[1]));
    if (!why.empty()) return name + ": " + why;
    settings.rings = static_cast<int>(values[0]);
    settings.sectors = static_cast<int>(values[1]);
    return "";
  }
  const std::string why = check_value(spec, values[0]);
  if (!why.empty()) return why;
  if (name == "flatjointTimestepFraction") settings.timestep_fraction = values[0];
  else if (name == "flatjointReferenceTemperature") settings.reference_temperature = values[0];
  else if (name == "flatjointExactSums") settings.exact_sums = values[0] == 1;
  else return name + ": not a global setting";
  return "";
}

std::string properties_help(const std::string& indent) {
  // per property a line of name, style, unit, default and allowed values, in columns as wide as
  // their longest entry, and its meaning on the next line
  std::vector<std::vector<std::string>> rows = {{"property", "style", "unit", "default", "allowed", ""}};
  for (const PropertySpec& s : properties()) {
    const std::string style = s.style == Style::kPerTypePair ? "peratomtypepair"
                              : s.style == Style::kPerType   ? "peratomtype"
                              : s.style == Style::kScalar    ? "scalar"
                                                             : "vector " + std::to_string(s.count);
    rows.push_back({s.name, style, s.unit, default_text(s), allowed_text(s), s.help});
  }
  std::vector<std::size_t> width(rows[0].size(), 0);
  for (const auto& r : rows)
    for (std::size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
  std::string out;
  for (const auto& r : rows) {
    std::string line = indent;
    for (std::size_t c = 0; c + 1 < r.size(); ++c) line += r[c] + std::string(width[c] + 2 - r[c].size(), ' ');
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
    if (&r != &rows.front()) out += indent + "    " + r.back() + "\n";
  }
  return out;
}

}  // namespace fj
