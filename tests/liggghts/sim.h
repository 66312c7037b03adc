// In-process LIGGGHTS for tests: the same library and style registration as liggghts-fj.
#pragma once

#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "atom.h"
#include "input.h"
#include "lammps.h"
#include "register_styles.h"
#include "variable.h"

#ifndef FJ_TEST_DECKS
#error "FJ_TEST_DECKS must name tests/decks"
#endif

// A number with full precision for deck commands (std::to_string keeps 6 decimals only).
inline std::string exact(double v) {
  char b[32];
  snprintf(b, sizeof b, "%.17g", v);
  return b;
}

class Sim {
public:
  explicit Sim(const std::vector<std::string>& vars = {}) {
    // FJ_TEST_VERBOSE=1 shows LIGGGHTS' screen output (and its error messages)
    const bool verbose = std::getenv("FJ_TEST_VERBOSE") != nullptr;
    const char* args[] = {"fj", "-log", "none", "-echo", "none", "-nocite", "-screen", "none"};
    // each LAMMPS instance re-registers LIGGGHTS' stock granular styles and prints a
    // "Style collision" line per style to std::cerr; silence that in tests
    std::streambuf* cerr_buf = std::cerr.rdbuf(nullptr);
    lmp_ = new LAMMPS_NS::LAMMPS(verbose ? 6 : 8, const_cast<char**>(args), MPI_COMM_WORLD);
    std::cerr.rdbuf(cerr_buf);
    fjl::register_styles(lmp_);
    for (const std::string& v : vars) cmd("variable " + v);
  }
  ~Sim() { delete lmp_; }
  Sim(const Sim&) = delete;
  Sim& operator=(const Sim&) = delete;

  void cmd(const std::string& line) { lmp_->input->one(line.c_str()); }
  void deck(const std::string& name) { lmp_->input->file((std::string(FJ_TEST_DECKS) + "/" + name).c_str()); }

  // per-atom values by atom tag (single rank)
  double f(int tag, int c) const { return lmp_->atom->f[index(tag)][c]; }
  double torque(int tag, int c) const { return lmp_->atom->torque[index(tag)][c]; }
  double x(int tag, int c) const { return lmp_->atom->x[index(tag)][c]; }
  LAMMPS_NS::LAMMPS* lmp() { return lmp_; }
  // value of an equal-style expression, e.g. "c_fjc[6]"
  double equal(const std::string& expr) {
    cmd("variable fj_test_q equal " + expr);
    LAMMPS_NS::Variable* v = lmp_->input->variable;
    return v->compute_equal(v->find(const_cast<char*>("fj_test_q")));
  }

private:
  int index(int tag) const { return lmp_->atom->map(tag); }
  LAMMPS_NS::LAMMPS* lmp_;
};
