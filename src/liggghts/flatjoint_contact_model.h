// "cohesion flatjoint" as a LIGGGHTS contact model. A partial specialisation of
// ContactModel<GranStyle<M,T,C,R,S>> for C = flatjoint: a bonded pair is handled by the bond
// alone; any other pair runs the deck's surface/normal/tangential/rolling models unchanged.
#pragma once

#include "fix_insert_stream.h"  // fix_insert_stream_predefined.h uses it without including it

#include "contact_models.h"
#include "flatjoint_adapter.h"
#include "granular_pair_style.h"
#include "granular_wall.h"
#include "pair_gran_base.h"

namespace LIGGGHTS {
namespace ContactModels {

static const int COHESION_FLATJOINT = fjl::kCohesionFlatJoint;

template <int M, int T, int R, int S>
class ContactModel<GranStyle<M, T, COHESION_FLATJOINT, R, S> > : public ContactModelBase {
  SurfaceModel<S> surfaceModel;
  NormalModel<M> normalModel;
  TangentialModel<T> tangentialModel;
  RollingModel<R> rollingModel;
  fjl::FlatJointBond bond;

public:
  static const int64_t STYLE_HASHCODE = GranStyle<M, T, COHESION_FLATJOINT, R, S>::HASHCODE;

  ContactModel(LAMMPS* lmp, IContactHistorySetup* hsetup, bool is_wall, const int64_t)
      : ContactModelBase(lmp, is_wall),
        surfaceModel(lmp, hsetup, this),
        normalModel(lmp, hsetup, this),
        tangentialModel(lmp, hsetup, this),
        rollingModel(lmp, hsetup, this),
        bond(lmp, hsetup, this) {}

  int64_t hashcode() { return STYLE_HASHCODE; }

  void registerSettings(Settings& settings) {
    surfaceModel.registerSettings(settings);
    normalModel.registerSettings(settings);
    tangentialModel.registerSettings(settings);
    rollingModel.registerSettings(settings);
  }
  void postSettings(IContactHistorySetup* hsetup) {
    surfaceModel.postSettings(hsetup, this);
    normalModel.postSettings(hsetup, this);
    tangentialModel.postSettings(hsetup, this);
    rollingModel.postSettings(hsetup, this);
  }
  void connectToProperties(PropertyRegistry& registry) {
    surfaceModel.connectToProperties(registry);
    normalModel.connectToProperties(registry);
    tangentialModel.connectToProperties(registry);
    rollingModel.connectToProperties(registry);
    bond.connectToProperties(registry);
  }
  void beginPass(SurfacesIntersectData& sidata, ForceData& fi, ForceData& fj) {
    surfaceModel.beginPass(sidata, fi, fj);
    normalModel.beginPass(sidata, fi, fj);
    tangentialModel.beginPass(sidata, fi, fj);
    rollingModel.beginPass(sidata, fi, fj);
    bond.beginPass(sidata);
  }
  void endPass(SurfacesIntersectData& sidata, ForceData& fi, ForceData& fj) {
    bond.endPass(sidata);
    rollingModel.endPass(sidata, fi, fj);
    tangentialModel.endPass(sidata, fi, fj);
    normalModel.endPass(sidata, fi, fj);
    surfaceModel.endPass(sidata, fi, fj);
  }
  double stressStrainExponent() { return normalModel.stressStrainExponent(); }
  void tally_pp(double val, int i, int j, int index) { surfaceModel.tally_pp(val, i, j, index); }
  void tally_pw(double val, int i, int j, int index) { surfaceModel.tally_pw(val, i, j, index); }
  bool checkSurfaceIntersect(SurfacesIntersectData& sidata) {
    return surfaceModel.checkSurfaceIntersect(sidata);
  }

  // A bonded pair (or one bonded now) is the bond's alone; the deck's models see the others.
  bool handled_by_bond(SurfacesCloseData& d, ForceData& fi, ForceData& fj) {
    if (!bond.bonded_or_installed(d)) return false;
    bond.apply_bond(d, fi, fj);
    return true;
  }

  void surfacesIntersect(SurfacesIntersectData& sidata, ForceData& fi, ForceData& fj) {
    if (handled_by_bond(sidata, fi, fj)) return;
    surfaceModel.surfacesIntersect(sidata, fi, fj);
    normalModel.surfacesIntersect(sidata, fi, fj);
    tangentialModel.surfacesIntersect(sidata, fi, fj);
    rollingModel.surfacesIntersect(sidata, fi, fj);
    sidata.has_force_update = true;  // the pair style sets it after this call for touching pairs
    bond.deliver_unbonded(sidata, fi, fj);
  }
  void endSurfacesIntersect(SurfacesIntersectData& sidata, TriMesh* mesh, ForceData& fi, ForceData&) {
    surfaceModel.endSurfacesIntersect(sidata, mesh, fi.delta_F);
  }
  void surfacesClose(SurfacesCloseData& scdata, ForceData& fi, ForceData& fj) {
    if (handled_by_bond(scdata, fi, fj)) return;
    surfaceModel.surfacesClose(scdata, fi, fj);
    normalModel.surfacesClose(scdata, fi, fj);
    tangentialModel.surfacesClose(scdata, fi, fj);
    rollingModel.surfacesClose(scdata, fi, fj);
    bond.deliver_unbonded(scdata, fi, fj);
  }

  bool contact_match(const std::string mtype, const std::string model) {
    Factory& f = Factory::instance();
    if (mtype == "surface") return S == f.getSurfaceModelId(model);
    if (mtype == "normal") return M == f.getNormalModelId(model);
    if (mtype == "cohesion") return COHESION_FLATJOINT == f.getCohesionModelId(model);
    if (mtype == "tangential") return T == f.getTangentialModelId(model);
    if (mtype == "rolling_friction") return R == f.getRollingModelId(model);
    return false;
  }
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

namespace fjl {

template <int M, int T, int R>
LIGGGHTS::PairStyles::IGranularPairStyle* create_flatjoint_pair(LAMMPS_NS::LAMMPS* lmp,
                                                                LAMMPS_NS::PairGran* parent,
                                                                int64_t hash) {
  using namespace LIGGGHTS::ContactModels;
  typedef ContactModel<GranStyle<M, T, COHESION_FLATJOINT, R, SURFACE_DEFAULT> > Model;
  return new LIGGGHTS::PairStyles::Granular<Model>(lmp, parent, hash);
}

template <int M, int T, int R>
void add_flatjoint_pair() {
  using namespace LIGGGHTS::ContactModels;
  typedef GranStyle<M, T, COHESION_FLATJOINT, R, SURFACE_DEFAULT> Style;
  LIGGGHTS::PairStyles::Factory::instance().addStyle("gran", Style::HASHCODE,
                                                     &create_flatjoint_pair<M, T, R>);
}

// Registers every (tangential, rolling) combination for one normal model.
template <int M>
void add_flatjoint_pairs_for_normal() {
  using namespace LIGGGHTS::ContactModels;
  add_flatjoint_pair<M, TANGENTIAL_HISTORY, ROLLING_OFF>();
  add_flatjoint_pair<M, TANGENTIAL_HISTORY, ROLLING_CDT>();
  add_flatjoint_pair<M, TANGENTIAL_HISTORY, ROLLING_EPSD>();
  add_flatjoint_pair<M, TANGENTIAL_HISTORY, ROLLING_EPSD2>();
  add_flatjoint_pair<M, TANGENTIAL_HISTORY, ROLLING_EPSD3>();
  add_flatjoint_pair<M, TANGENTIAL_NO_HISTORY, ROLLING_OFF>();
  add_flatjoint_pair<M, TANGENTIAL_NO_HISTORY, ROLLING_CDT>();
  add_flatjoint_pair<M, TANGENTIAL_NO_HISTORY, ROLLING_EPSD>();
  add_flatjoint_pair<M, TANGENTIAL_NO_HISTORY, ROLLING_EPSD2>();
  add_flatjoint_pair<M, TANGENTIAL_NO_HISTORY, ROLLING_EPSD3>();
}

// One translation unit per normal model family (parallel, fast builds).
void register_flatjoint_hertz();
void register_flatjoint_hooke();
void register_flatjoint_stiffness();

}  // namespace fjl
