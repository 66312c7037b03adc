# ---- heat conduction through flat joints (issue 16; tests/conduction.sh, tests/decks/conduction.in,
# docs/fix_flatjoint_conduction.md): closed forms, HS bounds, quenched slab, 1 vs 2 ranks, restart.
# Included from tests/CMakeLists.txt: include(conduction.cmake OPTIONAL)
add_test(NAME "conduction: chain, lattice, HS bounds, quenched slab, 1 vs 2 ranks and restart"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/conduction.sh" "${CMAKE_BINARY_DIR}" "${FJ_DECKS}"
                 "${CMAKE_CURRENT_BINARY_DIR}/conduction")
set_tests_properties("conduction: chain, lattice, HS bounds, quenched slab, 1 vs 2 ranks and restart" PROPERTIES
  PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL")
function(fj_bad_conduction name regex)
  add_test(NAME "bad input: ${name}"
           COMMAND liggghts-fj -log none -echo none ${ARGN} -in "${FJ_DECKS}/conduction.in")
  set_tests_properties("bad input: ${name}" PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
fj_bad_conduction("conductivity missing" "fix flatjoint/conduction: missing property flatjointThermalConductivity" -var withk 0)
fj_bad_conduction("heat capacity missing" "fix flatjoint/conduction: missing property thermalCapacity" -var withc 0)
fj_bad_conduction("negative heat transfer coefficient" "fix flatjoint/conduction: h -5: must be >= 0 W/\\(m\\^2 K\\)" -var case 5 -var h -5)
fj_bad_conduction("thermal increment above the stable one" "fix flatjoint/conduction: timestep 1 s is above the stable increment 0.266667 s .*: use timestep <= 0.266666 " -var dtth 1)  # the advice rounded down
fj_bad_conduction("negative conductivity" "flatjointThermalConductivity -1: must be >= 0 \\(atom types 1 1\\)" -var k1 -1)
fj_bad_conduction("zero heat capacity" "fix flatjoint/conduction: thermalCapacity 0: must be > 0 J/\\(kg K\\) \\(atom type 1\\)" -var cap 0)
fj_bad_conduction("heat capacity missing for a type" "Length not correct for variable thermalCapacity, length should be equal to 2 \\(= number of atom types\\)" -var caps 1)
# beside LIGGGHTS' fix heat/gran/conduction (unbonded contacts): bonded pairs through the bond alone, one clock
add_test(NAME "conduction: beside fix heat/gran/conduction, bonded pairs through the bond alone, contacts as LIGGGHTS conducts them"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/contact_conduction.sh" "${CMAKE_BINARY_DIR}" "${FJ_DECKS}"
                 "${CMAKE_CURRENT_BINARY_DIR}/contact_conduction")
set_tests_properties("conduction: beside fix heat/gran/conduction, bonded pairs through the bond alone, contacts as LIGGGHTS conducts them"
  PROPERTIES PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL")
add_test(NAME "bad input: conduction increments on another clock than fix heat/gran/conduction"
         COMMAND liggghts-fj -log none -echo none -var dtth 1e-3 -in "${FJ_DECKS}/contact_conduction.in")
set_tests_properties("bad input: conduction increments on another clock than fix heat/gran/conduction" PROPERTIES
  PASS_REGULAR_EXPRESSION "fix flatjoint/conduction: timestep 0.001 every 1: with fix hg heat/gran/conduction in the deck")
