// The flat-joint properties: one table (name, unit, default, allowed range, help line) that the
// checks, the LIGGGHTS property reader, `liggghts-fj -h` and a test against
// docs/cohesion_flatjoint.md all iterate over. A new property is one row here plus its doc line.
#pragma once

#include <string>
#include <vector>

namespace fj {

struct Material {          // per type pair, as the deck gives it
  double emod = 0;         // E*: local Young's modulus [Pa]
  double kratio = 1;       // K* = k_n / k_s [-]
  double tensile = 0;      // t: local tensile strength [Pa]
  double cohesion = 0;     // c: local cohesion [Pa]
  double friction_angle = 0;  // phi: local friction angle [deg]
  double friction = 0;     // mu: residual friction coefficient [-]
  double radius_multiplier = 1;  // lambda [-]
  double gap = 0;          // installation gap g_i [m]
  double conductivity = 0;  // k: thermal conductivity of the bond's elements [W/(m K)] (fix flatjoint/conduction)
  double fracture_energy = 0;        // G_I: mode I fracture energy of an element [J/m^2] (0: brittle)
  double shear_fracture_energy = 0;  // G_II: mode II fracture energy (shear at zero normal stress) [J/m^2]
  double softening = 1;              // shape of the softening law: 1 linear, 2 exponential
  double mode_mix_exponent = 1;      // eta of the Benzeggagh-Kenane mixed-mode energy [-]
};

// Whether the pair's elements soften with a fracture energy (else they fail brittle, as PFC's).
inline bool softens(const Material& m) { return m.fracture_energy > 0; }

// tan(phi) of the pair's local friction angle (given in degrees).
double tan_friction_angle(const Material& m);

// Run settings that are one value (or one small vector) for the whole deck.
struct Settings {
  int rings = 2, sectors = 8;      // flatjointElements (seed D3.1 Fig. 1: 2 x 8 = 16)
  double reference_temperature = 0;  // flatjointReferenceTemperature [K] (0: not given)
  double timestep_fraction = 1.0;  // flatjointTimestepFraction
  bool exact_sums = true;          // flatjointExactSums
};

// How a property is given with `fix ID all property/global NAME STYLE ...`.
enum class Style { kPerTypePair, kPerType, kScalar, kVector };

// One end of an allowed interval.
struct Bound {
  bool present = false;
  double value = 0;
  bool inclusive = false;
};

struct PropertySpec {
  const char* name;     // fix property/global name
  Style style;
  int count;            // values of a vector property (1 otherwise)
  const char* symbol;   // seed / PFC symbol (docs)
  const char* unit;     // "Pa", "m", "degrees", "-" (dimensionless)
  bool required;
  double fallback;      // default value (first value of a vector)
  Bound lower, upper;   // allowed interval (values must also be finite)
  bool integer;         // values must be whole numbers
  const char* help;     // one line: what it is
  double Material::*field;  // per-type-pair properties: where the value goes (nullptr otherwise)
  const char* needs = nullptr;  // another property that must be given with this one
  const char* needed_by = nullptr;  // a style that refuses to run without it (no default then)
};

// Every flat-joint property, in documentation order.
const std::vector<PropertySpec>& properties();
const PropertySpec* find_property(const std::string& name);
// The property whose name is nearest to `name` (fewest single-letter edits, ignoring case): the
// suggestion in a misspelt name's refusal.
const PropertySpec& closest_property(const std::string& name);

// Text of the allowed values, as the docs and the messages print them: "> 0", "[0, 90)", "0 or 1".
std::string allowed_text(const PropertySpec& s);
// Text of the default: "required", "1", "2 8".
std::string default_text(const PropertySpec& s);

// "" when v is allowed for s, else "NAME v: must be > 0" / "NAME v: allowed [0, 90) degrees".
std::string check_value(const PropertySpec& s, double v);
std::string check(const Material& m);  // the first failing per-pair property, or ""
// Stores the values a deck gave for global property `spec` in settings, or returns why they are
// not allowed ("flatjointExactSums 2: allowed 0 or 1"); settings is unchanged then.
std::string apply_setting(const PropertySpec& spec, const std::vector<double>& values, Settings& settings);

// The property part of `liggghts-fj -h`: one line per property (name, style, unit, default,
// allowed, meaning), each line starting with indent.
std::string properties_help(const std::string& indent);

}  // namespace fj
