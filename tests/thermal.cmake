# ---- thermal expansion of a bonded glass / alumina composite (issue 15, checks 3 and 4;
# tests/thermal_composite.sh, tests/decks/thermal_cell.in, docs/thermal_validation.md): a 2,500-sphere
# periodic cell; alpha* of single-phase cells = alpha, alpha* of a 0.248-inclusion cell against Levin's
# relation with its K* (2 %) and the HS-derived interval, the mean pressure of one inclusion against
# Selsing (12 %) and its finite-fraction form (5 %). About 35 s on 2 cores (two single-rank runs at once).
# Included from tests/CMakeLists.txt: include(thermal.cmake OPTIONAL)
add_test(NAME "thermal: composite expansion against Levin, HS bounds and Selsing"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/thermal_composite.sh" "${CMAKE_BINARY_DIR}" "${FJ_DECKS}"
                 "${CMAKE_CURRENT_BINARY_DIR}/thermal_composite")
set_tests_properties("thermal: composite expansion against Levin, HS bounds and Selsing" PROPERTIES
                     PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 300)

# MgO with hercynite inclusions fired and cooled (issue 31, tests/mh15.sh): a single phase cools
# unbroken, the mismatch fails matrix and interface elements, 1 vs 2 ranks identical (about 25 s)
add_test(NAME "mh15: firing and cooling: single phase unbroken, mismatch cracks, 1 vs 2 ranks identical"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/mh15.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_SOURCE_DIR}/examples" "${CMAKE_CURRENT_BINARY_DIR}/mh15")
set_tests_properties("mh15: firing and cooling: single phase unbroken, mismatch cracks, 1 vs 2 ranks identical" PROPERTIES
                     PASS_REGULAR_EXPRESSION "PASS: 3\\." FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 300)

# one hercynite grain placed by fj_pack's graded placement in an MgO cell against Selsing's pressure
# (issue 31, tests/mh15_selsing.sh; about 60 s of one core)
add_test(NAME "mh15: one hercynite inclusion in MgO against Selsing's pressure"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/mh15_selsing.sh" "${CMAKE_BINARY_DIR}" "${FJ_DECKS}" "${CMAKE_CURRENT_BINARY_DIR}/mh15_selsing")
set_tests_properties("mh15: one hercynite inclusion in MgO against Selsing's pressure" PROPERTIES
                     PASS_REGULAR_EXPRESSION "PASS: Selsing" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 300)

# ---- the thermal-shock C1525 study (examples/thermal_shock/c1525.sh) on a stand-in bar of closed-form
# strength: the bracket of the mean's 30 % drop, each packing's crossing, the change per doubling,
# resuming, bad input before any work (seconds)
add_test(NAME "thermal shock C1525: the bracket holds the mean's 30 % drop, packings, resume, bad input"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/c1525.sh" "${CMAKE_CURRENT_BINARY_DIR}/c1525")
set_tests_properties("thermal shock C1525: the bracket holds the mean's 30 % drop, packings, resume, bad input" PROPERTIES
                     PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 120)
