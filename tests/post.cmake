# Post-processing, specimen and calibration tools (included from tests/CMakeLists.txt).
# ---- post-processing tools
add_test(NAME "fj_bonds: known table and bad input"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/fj_bonds.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/fj_bonds")

# ---- fj_pack command line: errors name the option, value and range; nothing half-written
function(fj_pack_case name regex)
  add_test(NAME "fj_pack: ${name}" COMMAND fj_pack ${ARGN})
  set_tests_properties("fj_pack: ${name}" PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
fj_pack_case("phi out of range" "--phi 0.7: allowed \\(0, 0.66\\]" "${CMAKE_CURRENT_BINARY_DIR}/p.data" --phi 0.7)
fj_pack_case("bad periodic axes" "--periodic: xq: allowed none or letters x, y, z" "${CMAKE_CURRENT_BINARY_DIR}/p.data" --periodic xq)
fj_pack_case("image dims out of range" "--image-dims 0 along y: allowed 1..4096 voxels" "${CMAKE_CURRENT_BINARY_DIR}/p.data" --image "${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt" --image-dims 2 0 2 --voxel 1e-3)
fj_pack_case("image of the wrong size" "--image .*CMakeLists.txt: [0-9]+ bytes, where 2 x 2 x 2 one-byte voxels are 8" "${CMAKE_CURRENT_BINARY_DIR}/p.data" --image "${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt" --image-dims 2 2 2 --voxel 1e-3)
# a synthetic 2 x 2 x 2 image over a periodic cell: label 0 in x < L/2, 1 above; each half takes its phase
add_test(NAME "fj_pack: phases from a segmented image, fractions reported"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/image_phases.sh" "$<TARGET_FILE:fj_pack>" "${CMAKE_CURRENT_BINARY_DIR}/image_phases")
set_tests_properties("fj_pack: phases from a segmented image, fractions reported" PROPERTIES PASS_REGULAR_EXPRESSION "PASS: [0-9]+ spheres, each with its half" FAIL_REGULAR_EXPRESSION "FAIL")
fj_pack_case("existing output kept" "exists; give --force to overwrite it" "${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt")
fj_pack_case("no convergence, nothing written" "no overlap-free packing at phi 0.66 after 10 FIRE steps.*nothing written"
             "${CMAKE_CURRENT_BINARY_DIR}/never.data" --count 500 --phi 0.66 --max-steps 10 --periodic xyz)

# ---- fj_lattice: the positional command line checked like the options (name, value, range)
add_test(NAME "fj_lattice (post tools): jitter out of range" COMMAND fj_lattice "${CMAKE_CURRENT_BINARY_DIR}/l.data" 4 4 8 0.001 0.7)
set_tests_properties("fj_lattice (post tools): jitter out of range" PROPERTIES PASS_REGULAR_EXPRESSION "fj_lattice: jitter: 0.7: allowed \\[0, 0.5\\]")
add_test(NAME "fj_lattice (post tools): cells not a whole number" COMMAND fj_lattice "${CMAKE_CURRENT_BINARY_DIR}/l.data" 4 4 x 0.001)
set_tests_properties("fj_lattice (post tools): cells not a whole number" PROPERTIES PASS_REGULAR_EXPRESSION "fj_lattice: nz: x: allowed \\[1, 10000\\] \\(a whole number\\)")

# ---- fjpost: formulas against known curves, readers against malformed files, the command line
find_package(nlohmann_json 3 REQUIRED)  # the JSON cases parse fjpost's output
add_executable(fjpost_tests kernel/main.cpp post/test_analysis.cpp post/test_readers.cpp post/test_bounds.cpp post/test_calibrate.cpp
               post/test_calibrate_run.cpp post/test_report.cpp post/test_plots.cpp)
find_package(PNG REQUIRED)  # the plot tests read pixels back (libpng's simplified API)
target_link_libraries(fjpost_tests PRIVATE fjpost_report Catch2::Catch2 nlohmann_json::nlohmann_json PNG::PNG)
target_include_directories(fjpost_tests PRIVATE ${CMAKE_SOURCE_DIR}/src/kernel)  # fnv1a.h
target_compile_definitions(fjpost_tests PRIVATE FJ_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}" FJ_POST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/post/data")
# the docs test runs `fjpost -h` against docs/fjpost.md's synopsis and options table
target_compile_definitions(fjpost_tests PRIVATE FJ_FJPOST="$<TARGET_FILE:fjpost>" FJ_DOCS="${CMAKE_SOURCE_DIR}/docs")
add_dependencies(fjpost_tests fjpost)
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
# JSON by nlohmann-json: 5e10 in its shortest round-trip form (the parsed value: "fjpost: report: json ...")
fjpost_case("json" "\"kind\": \"tension\",\n +\"E_ap_Pa\": 50000000000\\.0,\n" "${FJ_POST_DATA}/bilinear_series.txt" --json --no-png)
fjpost_case("truncated bonds dump" "warning: .*truncated_bonds.dump:12: last snapshot truncated.*\n|bonds +2\n +partly_damaged +1\n +broken +1"
            "${FJ_POST_DATA}/truncated_bonds.dump")
fjpost_case("compute ID names the bond columns" "truncated_bonds.dump:[0-9]+: missing column c_bd\\[3\\]"
            "${FJ_POST_DATA}/truncated_bonds.dump" --compute-id bd)
fjpost_case("not a dump" "not_a_dump.txt:1: neither a LIGGGHTS dump" "${FJ_POST_DATA}/not_a_dump.txt")
fjpost_case("empty file" "empty.txt: empty file" "${FJ_POST_DATA}/empty.txt")
fjpost_case("missing column" "no_strain.txt: missing column 'gauge_strain'" "${FJ_POST_DATA}/no_strain.txt")
add_test(NAME "fjpost cli: foreign output directory refused"
         COMMAND fjpost "${FJ_POST_DATA}/bilinear_series.txt" --out "${FJ_POST_DATA}")
set_tests_properties("fjpost cli: foreign output directory refused" PROPERTIES
                     PASS_REGULAR_EXPRESSION "exists and was not made by fjpost; give another --out")
# two atoms moved by (0, 0, 1 mm) and (0, 3 mm, 4 mm): displacements 1 and 5 mm
fjpost_case("atom displacements" "atoms_matched +2\n +max_displacement_m +0.005\n +mean_displacement_m +0.003" "${FJ_POST_DATA}/atoms.dump")
# three spheres at 300 / 310 / 320 K; bonds 1-2 with 4 of 16 elements failed, 1-3 intact: damage
# 4/32, 4/16 and 0 (mean 0.125); a quench series with 40 failures, half by 0.3 s, fastest 200 /s
fjpost_case("temperature and damage per sphere" "temperature_mean_K +310\n +spheres_damaged +2\n +damage_mean +0.125\n"
            "${FJ_POST_DATA}/shock_atoms.dump" "${FJ_POST_DATA}/shock_bonds.dump" --no-png)
add_test(NAME "fjpost cli: every .vtp has one vertex cell per point, bonds their disc normal and radius" COMMAND ${CMAKE_COMMAND} -E env bash -c
         "rm -rf '${FJ_POST_OUT}/verts' && '$<TARGET_FILE:fjpost>' '${FJ_POST_DATA}/shock_atoms.dump' '${FJ_POST_DATA}/shock_bonds.dump' --no-png --out '${FJ_POST_OUT}/verts' > /dev/null && grep -cE 'NumberOfPoints=\"3\" +NumberOfVerts=\"3\"' '${FJ_POST_OUT}/verts/spheres.vtp' && grep -cE 'NumberOfPoints=\"2\" +NumberOfVerts=\"2\"' '${FJ_POST_OUT}/verts/bonds.vtp' && grep -c 'Name=\"normal\" NumberOfComponents=\"3\"' '${FJ_POST_OUT}/verts/bonds.vtp' && grep -c 'Name=\"radius_m\"' '${FJ_POST_OUT}/verts/cracks.vtp' && grep -c 'Name=\"tensile_strength_Pa\"' '${FJ_POST_OUT}/verts/bonds.vtp' && ! grep -h 'Name=\"c_' '${FJ_POST_OUT}'/verts/*.vtp && echo VERTS_OK")
set_tests_properties("fjpost cli: every .vtp has one vertex cell per point, bonds their disc normal and radius" PROPERTIES PASS_REGULAR_EXPRESSION "VERTS_OK")
fjpost_case("shock series" "element_failures +40\n +half_failures_at_s +0.3\n +fastest_cracking_per_s +200\n +fastest_cracking_at_s +0.3"
            "${FJ_POST_DATA}/shock_series.txt" --no-png)
# retained strength 1, 0.969, 0.375, 0.3125, 0.25 at dT 0, 10, 20, 40, 80 K: dT_c in (10, 20] K, a drop of 0.594 at 20 K
fjpost_case("retained strength" "dT_c_above_K +10\n +dT_c_below_K +20\n +largest_drop +0.59375\n +largest_drop_at_K +20\n +retained_at_largest_dT +0.25"
            "${FJ_POST_DATA}/retained_series.txt" --no-png)
# the bonds' dissipation against G_f b h = 61.375 J/m^2 x 0.1 m x 0.08 m = 0.491 J: (0.3 + 0.04) / 0.491
fjpost_case("wst bond dissipation against G_f times the ligament area"
            "bond_fracture_energy_at_cutoff_J +0.3\n.*bond_friction_energy_at_cutoff_J +0.04\n.*G_f_times_ligament_area_J +0.491\n.*bond_dissipation_over_G_f_area +0.69246"
            "${FJ_POST_DATA}/triangle_wst_energy.txt" --no-png)
fjpost_case("option beats file metadata" "sigma_NT_Pa +250000" "${FJ_POST_DATA}/triangle_wst.txt" --lever 0)
fjpost_case("two inputs, one output name" "two inputs would both write .*stress_strain.csv"
            "${FJ_POST_DATA}/bilinear_series.txt" "${FJ_POST_DATA}/bilinear_series.txt")
# six unit probes of the isotropic glass of seed Table 2: E 78 GPa, nu 0.206, A^U 0
# heating at alpha 8e-6 and cooling at 6e-6 from 1300 K: loop area 1 K, residual strain 2e-3
fjpost_case("dilatometry values" "branch1_heating_alpha_per_K +8e-06\n.*branch2_cooling_alpha_per_K +6e-06\n +loop_area_K +1\n +residual_strain +0.002"
            "${FJ_POST_DATA}/dilatometry_series.txt")
fjpost_case("probe values" "E_hill_Pa +7.8e\\+10\n +nu_hill +0.206\n +anisotropy_AU +[0-9.e+-]+e-1[0-9]\n" "${FJ_POST_DATA}/isotropic_probes.txt")
# B with E = E_ap of a tension series of the same run (50 GPa): 0.0101833
fjpost_case("wst with E from tension" "brittleness_B +0.0101833"
            "${FJ_POST_DATA}/triangle_wst_no_e.txt" "${FJ_POST_DATA}/bilinear_series.txt" --no-png)
# ---- the pictures of issue 19: crack map (counts, pixels, outline), the drawn strengths against the Weibull law
add_test(NAME "fjpost cli: crack map counts, pixels and WST outline"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/crack_map.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/crack_map")
set_tests_properties("fjpost cli: crack map counts, pixels and WST outline" PROPERTIES PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL")
# the 705 strengths fix flatjoint/weibull (m 3, sigma0 6 MPa) drew on a stored 4 x 4 x 4 FCC lattice
# (tests/post/data/README.md): KS distance 0.0550, above the 5 % critical value 0.0509, below the 1 %
# one 0.0611 (p 0.027): the test asserts p >= 0.01
fjpost_case("Weibull strengths" "ks_distance +0\\.055[0-9]*\n +ks_critical_5pct +0\\.0509[0-9]*\n +ks_critical_1pct +0\\.061[0-9]*\n +ks_p_value +0\\.(0[1-9]|[1-9])"
            "${FJ_POST_DATA}/weibull_bonds.dump" --weibull-m 3 --weibull-sigma0 6e6)
fjpost_case("Weibull law needs both parameters" "--weibull-m and --weibull-sigma0: give both"
            "${FJ_POST_DATA}/weibull_bonds.dump" --weibull-m 3)
fjpost_case("WST outline out of order" "--wst-outline 0.012,0.024,0.008,0.01,0.002,0.015: allowed 0 < NOTCH_W <= GROOVE_W and NOTCH_TIP < GROOVE_BOTTOM < TOP"
            "${FJ_POST_DATA}/wst_map.dump" --wst-outline 0.012,0.024,0.008,0.01,0.002,0.015)
fjpost_case("WST outline needs six numbers" "--wst-outline: .*6"
            "${FJ_POST_DATA}/wst_map.dump" --wst-outline 0.012,0.024)
# ---- fjcalibrate: round trip, resume after interruption, unreachable target
add_test(NAME "fjcalibrate: round trip, resume, unreachable target"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/calibrate.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/calibrate")
set_tests_properties("fjcalibrate: round trip, resume, unreachable target" PROPERTIES PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL")
add_test(NAME "fjcalibrate: a G_f target runs the WSTs of two packings with softening elements, G_f as fjpost's, resumed from the log"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/calibrate_gf.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/calibrate_gf")
set_tests_properties("fjcalibrate: a G_f target runs the WSTs of two packings with softening elements, G_f as fjpost's, resumed from the log" PROPERTIES
                     PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL")
# ---- fjcalibrate --checkpoint: a tension bar stopped with fjcalibrate and continued from its checkpoint
# logs the uninterrupted one's result bit for bit; against no checkpoints; a state cut short refused
add_test(NAME "fjcalibrate --checkpoint: a stopped tension simulation continued equals an uninterrupted one"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/tension_checkpoint.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/tension_checkpoint")
set_tests_properties("fjcalibrate --checkpoint: a stopped tension simulation continued equals an uninterrupted one" PROPERTIES
                     PASS_REGULAR_EXPRESSION "ALL PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 600)
fj_pack_case("inclusions need a periodic cube" "--inclusions 0.2 need a cubic box periodic on x, y and z" "${CMAKE_CURRENT_BINARY_DIR}/p.data" --inclusions 0.2)
fj_pack_case("inclusion fraction out of range" "--inclusions 0.8: allowed \\[0, 0.74048\\)" "${CMAKE_CURRENT_BINARY_DIR}/p.data" --periodic xyz --inclusions 0.8)
fj_pack_case("pores out of range" "--pores: 0.6: allowed \\[0, 0.5\\)" "${CMAKE_CURRENT_BINARY_DIR}/p.data" --pores 0.6)
fj_pack_case("grading: odd list" "--inclusion-grading: 3 numbers: allowed pairs D1 W1" "${CMAKE_CURRENT_BINARY_DIR}/p.data" --inclusions 0.1 --inclusion-grading 3e-3 1 2e-3)
fj_pack_case("grading: diameter below one sphere" "--inclusion-grading: diameter 0.001 \\(class 1\\): allowed \\[0.00166, " "${CMAKE_CURRENT_BINARY_DIR}/p.data" --inclusions 0.1 --inclusion-grading 1e-3 1)
fj_pack_case("grading: random fraction out of range" "--inclusions 0.600000 with --inclusion-grading: allowed \\(0, 0.5\\)" "${CMAKE_CURRENT_BINARY_DIR}/p.data" --inclusions 0.6 --inclusion-grading 3e-3 1)
fj_pack_case("pore grading with FCC inclusions" "--pore-grading with FCC --inclusions: give the inclusions a --inclusion-grading too" "${CMAKE_CURRENT_BINARY_DIR}/p.data" --periodic xyz --inclusions 0.1 --pores 0.05 --pore-grading 3e-3 1)
fj_pack_case("pore grading needs a porosity" "--pore-grading needs --pores P > 0" "${CMAKE_CURRENT_BINARY_DIR}/p.data" --pore-grading 3e-3 1)
fj_pack_case("graded inclusions and an image" "--image and --inclusion-grading: give the phases one way" "${CMAKE_CURRENT_BINARY_DIR}/p.data" --inclusions 0.1 --inclusion-grading 3e-3 1 --image "${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt" --image-dims 2 2 2 --voxel 1e-3)
add_test(NAME "fj_pack: graded inclusions and pores in a cut prism, fractions reported"
         COMMAND fj_pack "${CMAKE_CURRENT_BINARY_DIR}/graded.data" --force --count 3000 --aspect 1 1 0.5 --inclusions 0.15
                 --inclusion-grading 4e-3 0.5 2.5e-3 0.5 --pores 0.03 --pore-grading 2e-3 1 --inclusion-gap 1e-4)
set_tests_properties("fj_pack: graded inclusions and pores in a cut prism, fractions reported" PROPERTIES
  PASS_REGULAR_EXPRESSION "inclusions: [0-9]+ placed at random \\([0-9]+ draws\\), volume fraction 0.1[45][0-9]* of the solid \\(asked 0.1500\\).*pores: [0-9]+ placed at random \\([0-9]+ draws\\), volume fraction 0.0[23][0-9]* of the solid \\(asked 0.0300\\)")
# ---- fjcalibrate: one run per --work (two at once: one refused, exit 4), --work a regular file refused (exit 2)
add_test(NAME "fjcalibrate: two runs on one --work, one refused and the other's folder intact; --work a file refused"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/static_calibrate.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/calibrate_lock" lock)
set_tests_properties("fjcalibrate: two runs on one --work, one refused and the other's folder intact; --work a file refused" PROPERTIES
                     PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 300)
add_test(NAME "fjcalibrate: nu without a periodic cell refused" COMMAND fjcalibrate --work "${CMAKE_CURRENT_BINARY_DIR}/nocell" --nu 0.2)
set_tests_properties("fjcalibrate: nu without a periodic cell refused" PROPERTIES PASS_REGULAR_EXPRESSION "need --cell \\(a periodic cell\\)")
add_test(NAME "fjcalibrate: E_s / E_ap out of range refused" COMMAND fjcalibrate --work "${CMAKE_CURRENT_BINARY_DIR}/nocell" --es-ratio 1.5)
set_tests_properties("fjcalibrate: E_s / E_ap out of range refused" PROPERTIES PASS_REGULAR_EXPRESSION "--es-ratio: 1.5: allowed \\(0, 1\\]")
# a G_f target: its WST prism needed, softening elements needed, the prism alone refused
add_test(NAME "fjcalibrate: G_f without a WST prism refused" COMMAND fjcalibrate --work "${CMAKE_CURRENT_BINARY_DIR}/nowst" --gf 60)
set_tests_properties("fjcalibrate: G_f without a WST prism refused" PROPERTIES PASS_REGULAR_EXPRESSION "--gf needs --wst-specimen")
add_test(NAME "fjcalibrate: G_f with brittle elements refused" COMMAND fjcalibrate --work "${CMAKE_CURRENT_BINARY_DIR}/nowst"
         --gf 60 --start-gI 0 --wst-specimen "${CMAKE_SOURCE_DIR}/CMakeLists.txt")
set_tests_properties("fjcalibrate: G_f with brittle elements refused" PROPERTIES PASS_REGULAR_EXPRESSION "--start-gI 0 with --gf")
add_test(NAME "fjcalibrate: a WST prism without a G_f target refused" COMMAND fjcalibrate --work "${CMAKE_CURRENT_BINARY_DIR}/nowst"
         --strength 6e6 --specimen "${CMAKE_SOURCE_DIR}/CMakeLists.txt" --wst-specimen "${CMAKE_SOURCE_DIR}/CMakeLists.txt")
set_tests_properties("fjcalibrate: a WST prism without a G_f target refused" PROPERTIES PASS_REGULAR_EXPRESSION "--wst-specimen is used by --gf only")
add_test(NAME "fjcalibrate: the same WST prism twice refused" COMMAND fjcalibrate --work "${CMAKE_CURRENT_BINARY_DIR}/nowst"
         --gf 60 --wst-specimen "${CMAKE_SOURCE_DIR}/CMakeLists.txt" "${CMAKE_SOURCE_DIR}/CMakeLists.txt")
set_tests_properties("fjcalibrate: the same WST prism twice refused" PROPERTIES PASS_REGULAR_EXPRESSION "are the same prism \\(equal content\\)")
add_test(NAME "fjcalibrate: G_f out of range refused" COMMAND fjcalibrate --work "${CMAKE_CURRENT_BINARY_DIR}/nowst" --gf -3)
set_tests_properties("fjcalibrate: G_f out of range refused" PROPERTIES PASS_REGULAR_EXPRESSION "--gf: -3: allowed")
add_test(NAME "fj_bounds: glass / 30 % alumina HS bounds" COMMAND fj_bounds 78e9 0.206 340e9 0.24 --from 0.3 --to 0.3 --steps 1)
set_tests_properties("fj_bounds: glass / 30 % alumina HS bounds" PROPERTIES PASS_REGULAR_EXPRESSION "0.3 1.1412111e\\+11 1.3258533e\\+11")
include(post_faults.cmake OPTIONAL)   # post tools under faults: full disk, bad numbers, long lines (issue 14)
# ---- the example drivers' progress line (examples/common/progress.sh) on a known series: the bilinear
# curve ends at grip strain 2.5e-4 (25 % of 1e-3) and 3 MPa after an 8 MPa peak; 10 s in, 30 s left at that rate
add_test(NAME "examples: progress line of a known series"
         COMMAND bash -c "source '${CMAKE_SOURCE_DIR}/examples/common/progress.sh' && progress_line 'tension m = 3' '${FJ_POST_DATA}/bilinear_series.txt' grip_strain 1e-3 stress_Pa 1e-6 MPa 'note' 10 0.3")
set_tests_properties("examples: progress line of a known series" PROPERTIES PASS_REGULAR_EXPRESSION
  "^tension m = 3: grip_strain 0.00025 = 25 % of 1e-3, stress_Pa 3 MPa \\(peak 8 MPa\\), 10 s, 30 s left at this rate \\(note\\)\n$")
# a series whose first column is not the step (thermal_shock's quench: "# shock time_s ...", the stored
# quench series above): at 0.4 s of a 0.8 s quench, 40 element failures, 10 s in: 50 % and 10 s left
add_test(NAME "examples: progress line of a series without a step column"
         COMMAND bash -c "source '${CMAKE_SOURCE_DIR}/examples/common/progress.sh' && progress_line 'thermal_shock m = inf, dT = 40 K, quench' '${FJ_POST_DATA}/shock_series.txt' time_s 0.8 failures_tension 1 elements 'then the soak' 10")
set_tests_properties("examples: progress line of a series without a step column" PROPERTIES PASS_REGULAR_EXPRESSION
  "^thermal_shock m = inf, dT = 40 K, quench: time_s 0.4 = 50 % of 0.8, failures_tension 40 elements \\(peak 40 elements\\), 10 s, 10 s left at this rate \\(then the soak\\)\n$")
# a run continued from a checkpoint (segment a, then b from its step 2 on): the peak 300 N of a
# counts; continued after a stop (a untimed): 40 % done, 30 % at b's first row, 10 s of b: 1 min left
# at b's rate; with STOP 0.15 the fall over b (50 N per series second, b's 1 s of series in 10 s)
# gives 31 s; continued in one process (a timed too): 40 % in 10 s, 15 s left
add_test(NAME "examples: progress line of a run continued from a checkpoint"
         COMMAND bash -c "source '${CMAKE_SOURCE_DIR}/examples/common/progress.sh' && d=\$(mktemp -d) && printf '# wst step time opening fh\\n1 1 1e-5 100\\n2 2 2e-5 300\\n3 3 3e-5 250\\n' > \$d/a && printf '# wst step time opening fh\\n3 3 3e-5 250\\n4 4 4e-5 200\\n' > \$d/b && progress_line w \$d/b opening 1e-4 fh 1 N n 10 '' 1 \$d/a && progress_line w \$d/b opening 1e-4 fh 1 N n 10 0.15 1 \$d/a && progress_line w \$d/b opening 1e-4 fh 1 N n 10 '' 0 \$d/a; rm -rf \$d")
set_tests_properties("examples: progress line of a run continued from a checkpoint" PROPERTIES PASS_REGULAR_EXPRESSION
  "^w: opening 4e-05 = 40 % of 1e-4, fh 200 N \\(peak 300 N\\), 10 s, 1 min 0 s left at this rate \\(n\\)\nw: opening 4e-05 = 40 % of 1e-4, fh 200 N \\(peak 300 N\\), 10 s, 31 s left at this rate \\(n\\)\nw: opening 4e-05 = 40 % of 1e-4, fh 200 N \\(peak 300 N\\), 10 s, 15 s left at this rate \\(n\\)\n$")
# a there-and-back path (the dilatometry cycle 300 -> 1500 -> 300 K): 1,800 K of 2,400 moved = 75 %,
# 30 s in: 10 s left; counts printed whole (26275, not 2.628e+04); at the end of the path "this phase done"
add_test(NAME "examples: progress line along a there-and-back path, counts whole, a phase done"
         COMMAND bash -c "source '${CMAKE_SOURCE_DIR}/examples/common/progress.sh' && f=\$(mktemp) && printf '# raw step temperature failed_tension\\n1 300 26230\\n2 900 26231\\n3 1500 26250\\n4 900 26275\\n' > \$f && progress_line c \$f temperature 300:1500:300 failed_tension 1 elements n 30 && echo '5 300 26311' >> \$f && progress_line c \$f temperature 300:1500:300 failed_tension 1 elements n 40; rm -f \$f")
set_tests_properties("examples: progress line along a there-and-back path, counts whole, a phase done" PROPERTIES PASS_REGULAR_EXPRESSION
  "^c: temperature 900 = 75 % of the path 300 -> 1500 -> 300, failed_tension 26275 elements \\(peak 26275 elements\\), 30 s, 10 s left at this rate \\(n\\)\nc: temperature 300 = 100 % of the path 300 -> 1500 -> 300, failed_tension 26311 elements \\(peak 26311 elements\\), 40 s, this phase done \\(n\\)\n$")
