#include "flatjoint_contact_model.h"

void fjl::register_flatjoint_stiffness() {
  add_flatjoint_pairs_for_normal<LIGGGHTS::ContactModels::HERTZ_STIFFNESS>();
  add_flatjoint_pairs_for_normal<LIGGGHTS::ContactModels::HOOKE_STIFFNESS>();
}
