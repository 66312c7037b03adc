# ---- wedge splitting test (examples/wst deck, tests/wst.sh): bad input, the wedge's force relation,
# crack start at the notch, left/right symmetry, fjpost's G_f and B, 1 vs 2 ranks (about 1 min on 2 cores)
add_test(NAME "wst: force relation, crack at the notch, symmetry, fjpost, 1 vs 2 ranks"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/wst.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/wst")
set_tests_properties("wst: force relation, crack at the notch, symmetry, fjpost, 1 vs 2 ranks" PROPERTIES
                     PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 600)
