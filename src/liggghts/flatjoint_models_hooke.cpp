#include "flatjoint_contact_model.h"

void fjl::register_flatjoint_hooke() {
  add_flatjoint_pairs_for_normal<LIGGGHTS::ContactModels::HOOKE>();
}
