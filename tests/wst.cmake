# ---- wedge splitting test (examples/wst deck, tests/wst.sh): bad input, the wedge's force relation,
# crack start at the notch, left/right symmetry, fjpost's G_f and B, 1 vs 2 ranks (about 1 min on 2 cores)
add_test(NAME "wst: force relation, crack at the notch, symmetry, fjpost, 1 vs 2 ranks"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/wst.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/wst")
set_tests_properties("wst: force relation, crack at the notch, symmetry, fjpost, 1 vs 2 ranks" PROPERTIES
                     PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 600)

# ---- the WST resolution ladder (examples/wst/ladder.sh, ladder_summary.sh) on a stored synthetic
# ladder: bad input before any work, means, spreads, the straight-line extrapolation, the 5 %-per-doubling size, core-hours, plots (seconds)
add_test(NAME "wst ladder: bad input, summary against closed forms, plots"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/wst_ladder.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/wst_ladder")
set_tests_properties("wst ladder: bad input, summary against closed forms, plots" PROPERTIES
                     PASS_REGULAR_EXPRESSION "ALL PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 120)
# ---- the WST size-effect study (examples/wst/size_effect.sh, size_effect_summary.sh) and two ladders
# side by side (ladder_beside.sh) on stored synthetic data: bad input, Bazant's law recovered (seconds)
add_test(NAME "wst size effect: bad input, Bazant's law recovered, ladders side by side"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/size_effect.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/size_effect")
set_tests_properties("wst size effect: bad input, Bazant's law recovered, ladders side by side" PROPERTIES
                     PASS_REGULAR_EXPRESSION "all checks passed" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 60)
# ---- every example driver (examples/*/*.sh): bad input refused before any work, exit 2
add_test(NAME "example drivers: bad input refused before any work"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/example_drivers.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/example_drivers")
set_tests_properties("example drivers: bad input refused before any work" PROPERTIES
                     PASS_REGULAR_EXPRESSION "ALL PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 60)
# ---- WST checkpoints (in.wst -var checkpoint, run.sh FJ_CHECKPOINT): stopped and continued = never
# stopped, bit for bit; against no checkpoints; join_series.sh; other settings refused (about 1 min)
add_test(NAME "wst checkpoints: a stopped run continued equals an uninterrupted one"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/wst_checkpoint.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/wst_checkpoint")
set_tests_properties("wst checkpoints: a stopped run continued equals an uninterrupted one" PROPERTIES
                     PASS_REGULAR_EXPRESSION "ALL PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 600)
