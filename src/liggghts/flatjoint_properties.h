// Reads the flat-joint properties of a deck (fix property/global) into the kernel's types,
// iterating over the kernel's one property table (fj::properties()); every error names the
// property, the value and the allowed range, before the first step.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "flatjoint.h"
#include "lammps.h"

namespace fjl {

struct Law {
  fj::Material m;
  double tan_phi;  // tan(phi), made once
};

// The per-type-pair laws, 1-based as LIGGGHTS' types.
class LawTable {
public:
  LawTable() = default;
  explicit LawTable(int ntypes) : n_(ntypes), laws_((ntypes + 1) * (ntypes + 1)) {}
  int ntypes() const { return n_; }
  Law& at(int itype, int jtype) { return laws_[itype * (n_ + 1) + jtype]; }
  const Law& at(int itype, int jtype) const { return laws_[itype * (n_ + 1) + jtype]; }
  const std::vector<Law>& all() const { return laws_; }
  double max_gap() const;
  double max_modulus() const;

private:
  int n_ = 0;
  std::vector<Law> laws_;
};

struct DeckProperties {
  LawTable laws;
  fj::Settings settings;
  std::map<std::string, std::vector<double>> per_type;  // given per-atom-type properties, 1-based
  bool given(const std::string& name) const { return per_type.count(name) > 0 || given_globals.count(name) > 0; }
  std::map<std::string, bool> given_globals;            // scalar, vector, per-type-pair properties given
  // thermal expansion coefficient of each type (empty: no thermal expansion)
  const std::vector<double>* expansion() const {
    auto it = per_type.find("flatjointThermalExpansion");
    return it == per_type.end() ? nullptr : &it->second;
  }
};

DeckProperties read_properties(LAMMPS_NS::LAMMPS* lmp);

// The arguments of `fix ID GROUP property/global NAME STYLE [N] VALUES...`, checked as the fix is
// made: a NAME that starts with "flatjoint" must be a flat-joint property (else refused, naming the
// nearest one) and its values must be finite numbers (else refused, naming the property, the value
// and its place). Other names are LIGGGHTS' business and pass unchecked.
// `style` is the fix style the deck used: a flat-joint NAME under another than property/global is refused.
void check_property_global(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg, const char* style);

// What the forces depend on besides the atoms, for the exact continuation of a run: the
// element layout, the flat-joint laws and the values of every property/global fix (the deck's
// other contact models read theirs there too).
double property_signature(LAMMPS_NS::LAMMPS* lmp, const DeckProperties& p);

}  // namespace fjl
