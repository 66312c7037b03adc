// Registers liggghts-fj's styles with an installed, unmodified LIGGGHTS 3.8.0.
#pragma once

#include <string>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace fjl {

// Contact-model factories (process-wide, once) and fix/compute styles of this instance.
// The fix/compute styles are re-added whenever a box is made (create_box, read_data,
// read_restart), so they survive the 'clear' command.
void register_styles(LAMMPS_NS::LAMMPS* lmp);

// What -h prints: the add-on's styles.
std::string styles_help();

}  // namespace fjl
