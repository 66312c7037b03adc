#include "flatjoint_contact_model.h"

void fjl::register_flatjoint_hertz() {
  add_flatjoint_pairs_for_normal<LIGGGHTS::ContactModels::HERTZ>();
}
