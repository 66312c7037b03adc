find_package(Catch2 2 REQUIRED)
add_executable(fj_kernel_tests kernel/main.cpp kernel/test_flatjoint.cpp kernel/test_exact_sum.cpp kernel/test_weibull.cpp kernel/test_packing.cpp kernel/test_phases.cpp)
target_link_libraries(fj_kernel_tests PRIVATE fj_kernel fj_pack_lib Catch2::Catch2)
target_compile_options(fj_kernel_tests PRIVATE ${FJ_WARNINGS})
include(Catch)
catch_discover_tests(fj_kernel_tests TEST_PREFIX "kernel: ")

# ---- in-process LIGGGHTS decks (same library and registration as liggghts-fj)
set(FJ_TEST_DATA "${CMAKE_CURRENT_BINARY_DIR}/data")
add_executable(fj_liggghts_tests liggghts/main.cpp liggghts/test_two_spheres.cpp liggghts/test_extreme.cpp
                                 liggghts/test_weibull.cpp liggghts/test_damping.cpp liggghts/test_lattice.cpp)
target_link_libraries(fj_liggghts_tests PRIVATE fj_liggghts Catch2::Catch2)
target_compile_definitions(fj_liggghts_tests PRIVATE FJ_TEST_DECKS="${CMAKE_CURRENT_SOURCE_DIR}/decks"
                                                     FJ_TEST_DATA="${FJ_TEST_DATA}")
target_compile_options(fj_liggghts_tests PRIVATE -Wall -Wextra)
# the assembly for the stiff/extreme cases: 4 x 4 x 8 FCC cells, alumina-like inclusion of 2.5 mm
add_test(NAME "data: extreme assembly"
         COMMAND ${CMAKE_COMMAND} -E env bash -c "mkdir -p '${FJ_TEST_DATA}' && '$<TARGET_FILE:fj_lattice>' '${FJ_TEST_DATA}/extreme.data' 4 4 8 0.001 0.05 0.95 7 0.0025 && '$<TARGET_FILE:fj_lattice>' '${FJ_TEST_DATA}/weibull.data' 13 13 13 0.001")
set_tests_properties("data: extreme assembly" PROPERTIES FIXTURES_SETUP fj_data)
catch_discover_tests(fj_liggghts_tests TEST_PREFIX "liggghts: " PROPERTIES FIXTURES_REQUIRED fj_data)

# ---- bad input: one case per error, the message checked (tests/decks/bad_input.in)
set(FJ_DECKS "${CMAKE_CURRENT_SOURCE_DIR}/decks")
function(fj_bad_input name regex)
  add_test(NAME "bad input: ${name}"
           COMMAND liggghts-fj -log none -echo none ${ARGN} -in "${FJ_DECKS}/bad_input.in")
  set_tests_properties("bad input: ${name}" PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
fj_bad_input("E* <= 0" "flatjointYoungsModulus -1: must be > 0 \\(atom types 1 1\\)" -var emod -1)
fj_bad_input("K* <= 0" "flatjointStiffnessRatio 0: must be > 0" -var kratio 0)
fj_bad_input("t < 0" "flatjointTensileStrength -5: must be >= 0" -var ten -5)
fj_bad_input("c < 0" "flatjointCohesion -1e\\+06: must be >= 0" -var coh -1e6)
fj_bad_input("phi = 90" "flatjointFrictionAngle 90: allowed \\[0, 90\\) degrees" -var phi 90)
fj_bad_input("phi < 0" "flatjointFrictionAngle -1: allowed \\[0, 90\\) degrees" -var phi -1)
fj_bad_input("mu < 0" "flatjointFriction -0.1: must be >= 0" -var mu -0.1)
fj_bad_input("lambda <= 0" "flatjointRadiusMultiplier 0: must be > 0" -var rmul 0)
fj_bad_input("gap < 0" "flatjointInstallGap -1e-06: must be >= 0" -var gap -1e-6)
fj_bad_input("N_r too large" "flatjointElements: fj_nr 9: allowed 1..8" -var nr 9)
fj_bad_input("N_alpha zero" "flatjointElements: fj_nal 0: allowed 1..32" -var nal 0)
fj_bad_input("too many elements" "fj_nr x fj_nal = 256: allowed at most [0-9]+ elements" -var nr 8 -var nal 32)
fj_bad_input("non-integer elements" "flatjointElements 3.5 8: element counts must be integers" -var nr 3.5)
fj_bad_input("missing property" "missing property flatjointFrictionAngle" -var with_phi 0)
fj_bad_input("time step too large" "timestep 1e-06 s is above the stable limit 2.135[0-9]*e-07 s" -var dt 1e-6)
fj_bad_input("newton on" "requires newton pair off" -var newton on)
fj_bad_input("atom style without radius" "requires atom style sphere" -var atomic 1 -var style atomic)
fj_bad_input("unsupported normal model" "model luding tangential history rolling_friction off surface default is not supported with cohesion flatjoint" -var model luding)
fj_bad_input("weibull m <= 0" "fix flatjoint/weibull: global law: m 0: must be > 0 \\(or inf\\)" -var weibull 2)
fj_bad_input("weibull sigma0 <= 0" "fix flatjoint/weibull: global law: sigma0 -1: must be > 0" -var weibull 3)
fj_bad_input("weibull missing seed" "fix flatjoint/weibull: missing keyword seed" -var weibull 4)
fj_bad_input("weibull conflicting keywords" "fix flatjoint/weibull: keyword scatter given twice" -var weibull 5)
fj_bad_input("weibull unknown keyword" "fix flatjoint/weibull: unknown keyword modulus" -var weibull 6)
fj_bad_input("weibull after installation" "fix flatjoint/weibull: the bonds were installed at step 0 without it" -var weibull 7)
fj_bad_input("damping alpha out of range" "fix damping/local: alpha 1.5: must be a number in \\[0, 1\\)" -var damping 1)
fj_bad_input("damping missing alpha" "fix damping/local: missing keyword alpha" -var damping 2)
fj_bad_input("damping bad rotation value" "fix damping/local: rotation maybe: allowed yes, no" -var damping 3)
fj_bad_input("three element counts" "flatjointElements must be a vector of exactly 2 integers, N_r N_alpha \\(3 given\\)" -var nextra 3)
fj_bad_input("weibull pair type not an integer" "fix flatjoint/weibull: pair 1.7 1: atom types must be integers in 1..1" -var weibull 8)
fj_bad_input("weibull pair type beyond the box" "fix flatjoint/weibull: pair 1 2: atom types must be integers in 1..1" -var weibull 10)
fj_bad_input("weibull seed beyond 2^63-1" "fix flatjoint/weibull: seed 9223372036854775808: must be an integer in 1..9223372036854775807" -var weibull 9)
fj_bad_input("exact sums not 0 or 1" "property flatjointExactSums must be a scalar 0 or 1 \\(2 given\\)" -var exact 2)
fj_bad_input("no atom map" "needs an atom map to find bond partners: add 'atom_modify map array'" -var map 0)
# the message of a stop on one rank reaches the screen before the abort (no mpirun, no log)
fj_bad_input("non-finite force reported before the abort" "ERROR on proc 0: flatjoint: non-finite force or torque .*in the contact between atoms 1 and 2 at step 0" -var same 1)
fj_bad_input("unsupported tangential model" "tangential tan_luding .* is not supported with cohesion flatjoint" -var tangential tan_luding)

# ---- invariance of a bonded assembly in partial failure: 1 vs 2 ranks, restart
add_test(NAME "invariance: 1 vs 2 ranks and restart"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/invariance.sh" "${CMAKE_BINARY_DIR}" "${FJ_DECKS}"
                 "${CMAKE_CURRENT_BINARY_DIR}/invariance")

# ---- the executable: styles survive 'clear'; a stock deck gives the stock numbers
add_test(NAME "liggghts-fj: styles survive clear"
         COMMAND liggghts-fj -log none -echo none -var decks "${FJ_DECKS}" -var motion 1 -var vx 0.01
                 -in "${FJ_DECKS}/clear.in")
set_tests_properties("liggghts-fj: styles survive clear" PROPERTIES
                     PASS_REGULAR_EXPRESSION "CLEAR-OK bonds before 1 after 1" FAIL_REGULAR_EXPRESSION "ERROR")
add_test(NAME "liggghts-fj: stock packing deck equals /usr/bin/liggghts"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/stock_deck.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/stock")
add_test(NAME "liggghts-fj: -h lists the add-on styles" COMMAND liggghts-fj -h)
set_tests_properties("liggghts-fj: -h lists the add-on styles" PROPERTIES
                     PASS_REGULAR_EXPRESSION "cohesion flatjoint.*compute ID all flatjoint/local")

# ---- post-processing tools
add_test(NAME "fj_bonds: known table and bad input"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/fj_bonds.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/fj_bonds")

# ---- quasi-static tension (examples/tension deck): rate halving and 1 vs 2 ranks
add_test(NAME "tension: rate halving and 1 vs 2 ranks"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/tension.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/tension")
set_tests_properties("tension: rate halving and 1 vs 2 ranks" PROPERTIES PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL")

# ---- fj_pack command line: errors name the option, value and range; nothing half-written
function(fj_pack_case name regex)
  add_test(NAME "fj_pack: ${name}" COMMAND fj_pack ${ARGN})
  set_tests_properties("fj_pack: ${name}" PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
fj_pack_case("phi out of range" "--phi 0.7: allowed \\(0, 0.66\\]" "${CMAKE_CURRENT_BINARY_DIR}/p.data" --phi 0.7)
fj_pack_case("bad periodic axes" "--periodic xq: allowed none or letters x, y, z" "${CMAKE_CURRENT_BINARY_DIR}/p.data" --periodic xq)
fj_pack_case("existing output kept" "exists; give --force to overwrite it" "${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt")
fj_pack_case("no convergence, nothing written" "no overlap-free packing at phi 0.66 after 10 FIRE steps.*nothing written"
             "${CMAKE_CURRENT_BINARY_DIR}/never.data" --count 500 --phi 0.66 --max-steps 10 --periodic xyz)

# ---- fjpost: formulas against known curves, readers against malformed files, the command line
add_executable(fjpost_tests kernel/main.cpp post/test_analysis.cpp post/test_readers.cpp post/test_bounds.cpp post/test_calibrate.cpp)
target_link_libraries(fjpost_tests PRIVATE fjpost_lib Catch2::Catch2)
target_compile_definitions(fjpost_tests PRIVATE FJ_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
catch_discover_tests(fjpost_tests TEST_PREFIX "fjpost: ")
set(FJ_POST_DATA "${CMAKE_CURRENT_SOURCE_DIR}/post/data")
set(FJ_POST_OUT "${CMAKE_CURRENT_BINARY_DIR}/fjpost_out")
function(fjpost_case name regex)
  list(JOIN ARGN " " args)
  add_test(NAME "fjpost cli: ${name}" COMMAND ${CMAKE_COMMAND} -E env bash -c
           "rm -rf '${FJ_POST_OUT}/${name}' && '$<TARGET_FILE:fjpost>' ${args} --out '${FJ_POST_OUT}/${name}' 2>&1")
  set_tests_properties("fjpost cli: ${name}" PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
# bilinear curve: E_ap 50 GPa, peak 8 MPa at 2e-4, E_s 40 GPa
fjpost_case("tension values" "E_ap_Pa +5e\\+10\n.*strength_Pa +8e\\+06\n +peak_strain +0.0002\n +E_s_Pa +4e\\+10\n +E_s_over_E_ap +0.8\n"
            "${FJ_POST_DATA}/bilinear_series.txt")
# triangle F_H(opening) from F_V through a 10 degree wedge: G_f 61.375, sigma_NT 625 kPa, B 0.016972
fjpost_case("wst values" "F_H_max_N +2000\n.*G_f_J_per_m2 +61.375\n.*sigma_NT_Pa +625000\n +l_ch_m +4.7136\n +brittleness_B +0.016972"
            "${FJ_POST_DATA}/triangle_wst.txt")
fjpost_case("json" "\"kind\": \"tension\", \"E_ap_Pa\": 5e\\+10" "${FJ_POST_DATA}/bilinear_series.txt" --json --no-png)
fjpost_case("truncated bonds dump" "warning: .*truncated_bonds.dump:12: last snapshot truncated.*\n|bonds +2\n +partly_damaged +1\n +broken +1"
            "${FJ_POST_DATA}/truncated_bonds.dump")
fjpost_case("not a dump" "not_a_dump.txt:1: neither a LIGGGHTS dump" "${FJ_POST_DATA}/not_a_dump.txt")
fjpost_case("empty file" "empty.txt: empty file" "${FJ_POST_DATA}/empty.txt")
fjpost_case("missing column" "no_strain.txt: missing column 'gauge_strain'" "${FJ_POST_DATA}/no_strain.txt")
add_test(NAME "fjpost cli: foreign output directory refused"
         COMMAND fjpost "${FJ_POST_DATA}/bilinear_series.txt" --out "${FJ_POST_DATA}")
set_tests_properties("fjpost cli: foreign output directory refused" PROPERTIES
                     PASS_REGULAR_EXPRESSION "exists and was not made by fjpost; give another --out")
# two atoms moved by (0, 0, 1 mm) and (0, 3 mm, 4 mm): displacements 1 and 5 mm
fjpost_case("atom displacements" "atoms_matched +2\n +max_displacement_m +0.005\n +mean_displacement_m +0.003" "${FJ_POST_DATA}/atoms.dump")
fjpost_case("option beats file metadata" "sigma_NT_Pa +250000" "${FJ_POST_DATA}/triangle_wst.txt" --lever 0)
fjpost_case("two inputs, one output name" "two inputs would both write .*stress_strain.csv"
            "${FJ_POST_DATA}/bilinear_series.txt" "${FJ_POST_DATA}/bilinear_series.txt")
# six unit probes of the isotropic glass of seed Table 2: E 78 GPa, nu 0.206, A^U 0
fjpost_case("probe values" "E_hill_Pa +7.8e\\+10\n +nu_hill +0.206\n +anisotropy_AU +[0-9.e+-]+e-1[0-9]\n" "${FJ_POST_DATA}/isotropic_probes.txt")
# B with E = E_ap of a tension series of the same run (50 GPa): 0.0101833
fjpost_case("wst with E from tension" "brittleness_B +0.0101833"
            "${FJ_POST_DATA}/triangle_wst_no_e.txt" "${FJ_POST_DATA}/bilinear_series.txt" --no-png)
# ---- periodic homogenisation (examples/homogenisation deck): lattice closed forms, 1 vs 2 ranks, HS bounds
add_test(NAME "homogenisation: lattices, 1 vs 2 ranks, HS bounds"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/homogenisation.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/homogenisation")
set_tests_properties("homogenisation: lattices, 1 vs 2 ranks, HS bounds" PROPERTIES PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL")
# ---- fjcalibrate: round trip, resume after interruption, unreachable target
add_test(NAME "fjcalibrate: round trip, resume, unreachable target"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/calibrate.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/calibrate")
set_tests_properties("fjcalibrate: round trip, resume, unreachable target" PROPERTIES PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL")
fj_pack_case("inclusions need a periodic cube" "--inclusions 0.2 need a cubic box periodic on x, y and z" "${CMAKE_CURRENT_BINARY_DIR}/p.data" --inclusions 0.2)
fj_pack_case("inclusion fraction out of range" "--inclusions 0.8: allowed \\[0, 0.74048\\)" "${CMAKE_CURRENT_BINARY_DIR}/p.data" --periodic xyz --inclusions 0.8)
fj_pack_case("pores out of range" "--pores 0.6: allowed \\[0, 0.5\\)" "${CMAKE_CURRENT_BINARY_DIR}/p.data" --pores 0.6)
add_test(NAME "fjcalibrate: nu without a periodic cell refused" COMMAND fjcalibrate --work "${CMAKE_CURRENT_BINARY_DIR}/nocell" --nu 0.2)
set_tests_properties("fjcalibrate: nu without a periodic cell refused" PROPERTIES PASS_REGULAR_EXPRESSION "need --cell \\(a periodic cell\\)")
add_test(NAME "fjcalibrate: E_s / E_ap out of range refused" COMMAND fjcalibrate --work "${CMAKE_CURRENT_BINARY_DIR}/nocell" --es-ratio 1.5)
set_tests_properties("fjcalibrate: E_s / E_ap out of range refused" PROPERTIES PASS_REGULAR_EXPRESSION "--es-ratio 1.5: allowed \\(0, 1\\]")
add_test(NAME "fj_bounds: glass / 30 % alumina HS bounds" COMMAND fj_bounds 78e9 0.206 340e9 0.24 --from 0.3 --to 0.3 --steps 1)
set_tests_properties("fj_bounds: glass / 30 % alumina HS bounds" PROPERTIES PASS_REGULAR_EXPRESSION "0.3 1.1412111e\\+11 1.3258533e\\+11")
include(wst.cmake OPTIONAL)   # the wedge splitting test (examples/wst)
include(post_faults.cmake OPTIONAL)   # post tools under faults: full disk, bad numbers, long lines (issue 14)
# ---- energy of undamped bonded assemblies at 0.9 dt_crit: spinning pair, random pair, 13-sphere cluster
add_test(NAME "energy: no drift at 0.9 dt_crit, spin about the bond axis included"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/energy.sh" "${CMAKE_BINARY_DIR}" "${FJ_DECKS}" "${CMAKE_CURRENT_BINARY_DIR}/energy")
set_tests_properties("energy: no drift at 0.9 dt_crit, spin about the bond axis included" PROPERTIES PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL")
# ---- faults: pair_style again, bonds displaced out of range between runs, blow-up, the suggested step
add_test(NAME "faults: refused, counted or stopped with a message"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/faults.sh" "${CMAKE_BINARY_DIR}" "${FJ_DECKS}" "${CMAKE_CURRENT_BINARY_DIR}/faults")
set_tests_properties("faults: refused, counted or stopped with a message" PROPERTIES PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL")
# ---- fracture reproduced bit for bit: 1, 2, 4 ranks, a split run, a restart
add_test(NAME "reproduce: fracture bit for bit on 1, 2, 4 ranks, split and restarted"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/reproduce.sh" "${CMAKE_BINARY_DIR}" "${FJ_DECKS}" "${CMAKE_CURRENT_BINARY_DIR}/reproduce")
set_tests_properties("reproduce: fracture bit for bit on 1, 2, 4 ranks, split and restarted" PROPERTIES PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL")
