# Post-processing and tool executables under faults (issue 14, "Bad input and nothing lost"):
# full disk, bad numbers, cut and overlong files, PLplot aborts, fjcalibrate's log and its
# simulations when it is killed. Each case fails on the tools before the fix and passes after.
# Included at the end of tests/CMakeLists.txt.

# ---- post/lib: unit cases (whole-file writes under a file-size limit, PLplot aborts, readers)
add_executable(post_fault_tests kernel/main.cpp post/test_faults.cpp)
target_link_libraries(post_fault_tests PRIVATE fjpost_lib Catch2::Catch2)
target_compile_definitions(post_fault_tests PRIVATE FJ_POST_FAULTS_TMP="${CMAKE_CURRENT_BINARY_DIR}/post_faults_unit")
catch_discover_tests(post_fault_tests TEST_PREFIX "post_faults: ")

# ---- the executables: tests/post_faults.sh CASE asserts exit status, message and that no file is left
function(post_fault name case)
  add_test(NAME "post_faults: ${name}"
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/post_faults.sh" "${CMAKE_BINARY_DIR}"
                   "${CMAKE_CURRENT_BINARY_DIR}/post_faults/${case}" "${case}")
  set_tests_properties("post_faults: ${name}" PROPERTIES PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL"
                       TIMEOUT 60 ${ARGN})
endfunction()
post_fault("fjpost on a full disk: no half-written VTK, exit 1" fjpost_full_disk)
post_fault("fjpost on a full disk: no half-written PNG, exit 1" fjpost_full_disk_png)
post_fault("fj_bonds on a full disk: no half-written VTK or CSV, exit 1" fj_bonds_full_disk)
post_fault("fj_bonds: two outputs named to one file refused" fj_bonds_one_file_twice)
post_fault("fj_plot on a full disk: no half-written PNG, exit 1" fj_plot_full_disk)
post_fault("fj_pack on a full disk: no half-written data file, exit 1" fj_pack_full_disk)
post_fault("fjcalibrate on a full disk: no half-written calibration.md, exit 1" fjcalibrate_full_disk)
post_fault("fjpost: a whole last row with nan refused with file:line and column" fjpost_nan_in_whole_last_row)
post_fault("fjpost: a bond dump whose only snapshot is cut named as such" fjpost_only_snapshot_cut)
post_fault("fjpost: missing file and bad options exit 2" fjpost_exit_status_2)
post_fault("fjpost, fj_bonds, fj_plot: a 64 MB line refused at 1 MiB in little memory" long_line)
post_fault("fj_bonds reads with post/lib: truncated last snapshot skipped, bad step with file:line" fj_bonds_shared_reader)
post_fault("fj_plot: a constant or near-constant column plotted, no PLplot abort" fj_plot_constant_column)
post_fault("fj_plot: nan scale, non-finite values, overflowing ranges, bad error bars and legend places refused" fj_plot_bad_numbers)
post_fault("fj_bounds: infinite or nan moduli refused with the range" fj_bounds_infinite_modulus)
post_fault("fj_pack: infinite or huge radii refused with the range" fj_pack_radii)
post_fault("fjcalibrate: a log line without values runs again" fjcalibrate_log_line_without_values)
post_fault("fj_bounds: stdout redirected to a full disk gives exit 1" stdout_full_disk)
post_fault("docs cite no file outside the repository" docs_in_repository)

# ---- fjcalibrate killed: its simulations (own process groups) die with it
foreach(sig KILL TERM)
  add_test(NAME "post_faults: fjcalibrate killed by SIG${sig} leaves no simulation running"
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/post_calibrate_kill.sh" "${CMAKE_BINARY_DIR}"
                   "${CMAKE_CURRENT_BINARY_DIR}/post_faults/kill_${sig}" ${sig})
  set_tests_properties("post_faults: fjcalibrate killed by SIG${sig} leaves no simulation running" PROPERTIES
                       PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 60)
endforeach()
