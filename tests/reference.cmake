# ---- the stored-reference tier (issue 13; tests/reference/reference.sh, tests/decks/reference.in):
# per-atom forces, torques and positions, per-bond state and the global flat-joint counts after
# N steps of a small block in partial failure with friction, against tests/reference/CASE.ref
# at 1e-10, on 1 rank, on 2 ranks and after a restart. The stored files are rewritten only on
# purpose: FJ_REGENERATE_REFERENCE=1 ctest -R "^reference: "
function(fj_reference case title)
  add_test(NAME "reference: ${case}, ${title}: 1 rank, 2 ranks, restart"
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/reference/reference.sh" "${CMAKE_BINARY_DIR}" "${FJ_DECKS}"
                   "${CMAKE_CURRENT_BINARY_DIR}/reference/${case}" "${case}")
  set_tests_properties("reference: ${case}, ${title}: 1 rank, 2 ranks, restart" PROPERTIES
                       PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 300)
endfunction()
fj_reference(fj16 "2 x 8 elements, hertz")
fj_reference(fj1 "1 element, hertz")
fj_reference(hooke "2 x 8 elements, hooke/stiffness")
