# Regression tests: the real driver on the input decks of input/ and on bad scenes.
# Debian's interpreter when it is there (tools/dev installs it): the checks need only its
# standard library, and a version manager's shim in front of PATH (pyenv) costs 0.7 s per start,
# which the suite pays in every test below. docs/performance.md, "Test suite and CI".
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(GB_RUN_SCENE ${CMAKE_CURRENT_SOURCE_DIR}/run_scene.py)
set(GB_OUT ${CMAKE_BINARY_DIR}/test-output)

file(GLOB GB_SCENES ${PROJECT_SOURCE_DIR}/input/*.xml)
foreach(scene IN LISTS GB_SCENES)
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME scene_${name}
    COMMAND ${Python3_EXECUTABLE} ${GB_RUN_SCENE} $<TARGET_FILE:grainbridge> ${scene} ${GB_OUT}/${name})
  set_tests_properties(scene_${name} PROPERTIES LABELS "regression")
endforeach()

# 1 and 2 ranks: displacements, rotations and energies agree to 1e-12 (norm-wise). Internal
# forces too, except in the bending-dominated transverse shear: there the bond slip
# dt = qy_b - qy_a - l_a w_a - l_b w_b (~4e-14 m) is a difference of ~1e-7 m terms, so shear
# forces carry eps * 1e-7 / 4e-14 ~ 5e-10 relative round-off on any number of ranks (measured
# 3.2e-10); that test allows 1e-9 on the force columns and on external_work and total, which
# integrate the reactions (measured 2.2e-10). The coupled transverse scenes are not here: their
# Newton stops at the round-off floor of the glue preload (1e-8 relative, see the scenes); they
# are compared to their tolerance below (ranks_agree_1_to_4_*), and the coupled model itself on 1
# and 2 ranks by coupling_model_test_np2.
foreach(case "dem_axial_compression;1e-12" "dem_transverse_shear;1e-9" "dem_axial_pulse;1e-12"
             "fe_cantilever_tip_load;1e-12" "coupled_axial_bridging_scale;1e-12"
             "coupled_axial_interface;1e-12" "dem_chain_breaks_at_weakest_bond;1e-12"
             "coupled_axial_pulse_handshake_damping;1e-12"
             "dem_striker_hits_chain;1e-12" "dem_heterogeneous_chain_breaks;1e-12"
             "coupled_axial_pulse_multirate;1e-12" "coupled_axial_tension_pulse_breaks;1e-12"
             "coupled_striker_hits_chain;1e-12" "dem_indenter_quasi_static_implicit;1e-12"
             "coupled_striker_window_grows;1e-12")
  list(GET case 0 name)
  list(GET case 1 force_tol)
  add_test(NAME ranks_agree_${name}
    COMMAND ${Python3_EXECUTABLE} ${GB_RUN_SCENE} $<TARGET_FILE:grainbridge>
            ${PROJECT_SOURCE_DIR}/input/${name}.xml ${GB_OUT}/ranks_${name} --ranks-agree
            ${MPIEXEC_EXECUTABLE} ${force_tol})
  set_tests_properties(ranks_agree_${name} PROPERTIES PROCESSORS 2 LABELS "regression;mpi;agreement"
    ENVIRONMENT "${GB_MPI_TEST_ENVIRONMENT}")
endforeach()

# 1 against 2, 3 and 4 ranks (issue 17, point 7: the true bounds, docs/verification.md section 6).
# Linear DE and FE scenes: round-off (measured <= 3.3e-16 DE; FE displacements <= 1.4e-13 and
# reactions <= 7.7e-13: the Belos tolerance 1e-14 times the beam's conditioning, so reactions get
# 1e-11). The transverse coupled scenes: Newton stops at the scene's Relative Tolerance (1e-7
# Interface, 1e-8 Bridging Scale: the round-off floor of the glue preload), not at round-off, and
# the states of two rank counts differ by about that (measured 1.6e-8 and 2.3e-9). Asserted: twice
# the tolerance (each state off by up to the tolerance; an assumption these measurements support,
# not a theorem: a residual bound becomes a state bound through the conditioning).
foreach(case "dem_axial_compression;1e-12;1e-12" "fe_cantilever_tip_load;1e-11;1e-12"
             "coupled_transverse_interface;2e-7;2e-7" "coupled_transverse_bridging_scale;2e-8;2e-8")
  list(GET case 0 name)
  list(GET case 1 force_tol)
  list(GET case 2 tol)
  add_test(NAME ranks_agree_1_to_4_${name}
    COMMAND ${Python3_EXECUTABLE} ${GB_RUN_SCENE} $<TARGET_FILE:grainbridge>
            ${PROJECT_SOURCE_DIR}/input/${name}.xml ${GB_OUT}/ranks4_${name} --ranks-agree
            ${MPIEXEC_EXECUTABLE} ${force_tol} ${tol} 2,3,4)
  set_tests_properties(ranks_agree_1_to_4_${name} PROPERTIES PROCESSORS 2 LABELS "regression;mpi;agreement"
    ENVIRONMENT "${GB_MPI_TEST_ENVIRONMENT}")
endforeach()

# The partitioned coupled scenes on 3 and 4 ranks, with their closed-form checks: there a rank owns
# no unknown of one block (the continuum's 9 dofs on 3 ranks), which gave Belos NaN norms at step 1
# until each block's linear solve moved to a communicator of its own ranks (issue 17, point 5;
# BlockIterativeSolver's BlockData, docs/solvers.md "Partitioned blocks on many ranks").
foreach(case "coupled_transverse_bridging_scale_partitioned;3" "coupled_transverse_bridging_scale_partitioned;4"
             "coupled_axial_pulse_bridging_scale_partitioned;3")
  list(GET case 0 name)
  list(GET case 1 np)
  add_test(NAME scene_${name}_np${np}
    COMMAND ${Python3_EXECUTABLE} ${GB_RUN_SCENE} $<TARGET_FILE:grainbridge>
            ${PROJECT_SOURCE_DIR}/input/${name}.xml ${GB_OUT}/${name}_np${np} --on-ranks ${np}
            ${MPIEXEC_EXECUTABLE})
  set_tests_properties(scene_${name}_np${np} PROPERTIES PROCESSORS 2 LABELS "regression;mpi"
    ENVIRONMENT "${GB_MPI_TEST_ENVIRONMENT}")
endforeach()

# Scene families: every XML of a folder runs through run_scene.py in one mode.
function(gb_scene_family folder prefix mode)
  file(GLOB scenes ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.xml)
  foreach(scene IN LISTS scenes)
    get_filename_component(name ${scene} NAME_WE)
    add_test(NAME ${prefix}_${name}
      COMMAND ${Python3_EXECUTABLE} ${GB_RUN_SCENE} $<TARGET_FILE:grainbridge> ${scene}
              ${GB_OUT}/${prefix}_${name} ${mode})
    set_tests_properties(${prefix}_${name} PROPERTIES LABELS "regression")
  endforeach()
endfunction()
gb_scene_family(bad_scenes bad_scene --bad)            # exit 2, expected message, no output
gb_scene_family(stopping_scenes stopping_scene --stops)  # exit 3, last good state, summary says why
gb_scene_family(extreme_scenes extreme_scene "")         # issue 6 extremes: the closed-form answer

# Nothing outside a validator writes a default into a scene: a transient scene without "Final Time"
# runs the solver's default (1e-3 s, docs/input-reference.md) with and without --quiet.
add_test(NAME driver_quiet_keeps_solver_defaults
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_defaults_untouched.py $<TARGET_FILE:grainbridge>
          ${CMAKE_CURRENT_SOURCE_DIR}/default_scenes/newmark_without_final_time.xml ${GB_OUT}/quiet_defaults
          Newmark 1e-3)
set_tests_properties(driver_quiet_keeps_solver_defaults PROPERTIES TIMEOUT 300 LABELS "regression")

# A partitioned coupled scene without "Piro -> Solver Type" runs with the default (NOX).
add_test(NAME driver_partitioned_without_solver_type
  COMMAND ${Python3_EXECUTABLE} ${GB_RUN_SCENE} $<TARGET_FILE:grainbridge>
          ${CMAKE_CURRENT_SOURCE_DIR}/default_scenes/partitioned_without_solver_type.xml
          ${GB_OUT}/partitioned_without_solver_type)
set_tests_properties(driver_partitioned_without_solver_type PROPERTIES TIMEOUT 300 LABELS "regression")

# An Arlequin scene with Lagrange multipliers that names no linear solver runs (Amesos2 chosen for
# the saddle point) and keeps the shipped scene's closed-form checks (issue 17, point 5).
add_test(NAME driver_arlequin_without_linear_solver
  COMMAND ${Python3_EXECUTABLE} ${GB_RUN_SCENE} $<TARGET_FILE:grainbridge>
          ${CMAKE_CURRENT_SOURCE_DIR}/default_scenes/arlequin_without_linear_solver.xml
          ${GB_OUT}/arlequin_without_linear_solver)
set_tests_properties(driver_arlequin_without_linear_solver PROPERTIES TIMEOUT 300 LABELS "regression")

# A check_*.py script run as `SCRIPT EXE INPUT WORKDIR CASE NP [MPIEXEC]` (tests/driver), under
# mpirun for NP > 1; exit 77 is a skip (a tmpfs case without root).
function(gb_driver_check name script np timeout input workdir case)
  set(launch)
  if(np GREATER 1)
    set(launch ${MPIEXEC_EXECUTABLE})
  endif()
  add_test(NAME ${name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:grainbridge> ${input} ${workdir}
            ${case} ${np} ${launch})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} PROCESSORS ${np} LABELS "regression"
    ENVIRONMENT "${GB_MPI_TEST_ENVIRONMENT}" SKIP_RETURN_CODE 77)
endfunction()

# An output interval changes which steps are written, not what is written (issue 16, point 2):
# the coupled observer evaluates only the written steps, and its tables at Interval 7 are those
# of the run at Interval 1 (every step evaluated), the breaking bond's tables included.
add_test(NAME driver_output_interval_coupled
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_output_interval.py $<TARGET_FILE:grainbridge> 1
          $<TARGET_FILE:grainbridge> 7 ${PROJECT_SOURCE_DIR}/input/coupled_axial_tension_pulse_breaks.xml
          ${GB_OUT}/output_interval_coupled)
set_tests_properties(driver_output_interval_coupled PROPERTIES LABELS "regression" TIMEOUT 300)

# The striker in a coupled bar (Continuum Side = Left) against the same bar all in DE: the
# striker's record and the broken bonds are the full chain's (the contact and the breaks are over
# before the wave reaches the overlap); the far field is printed (docs/performance.md, "The
# striker in a coupled bar"). Label agreement: two runs' numbers compared (the sanitizer pass
# runs each scene itself as scene_*).
foreach(name coupled_striker_hits_chain coupled_striker_breaks_bonds coupled_indenter_pushes_window
             coupled_striker_window_grows)
  add_test(NAME driver_striker_window_${name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_striker_window.py $<TARGET_FILE:grainbridge>
            ${PROJECT_SOURCE_DIR}/input/${name}.xml ${GB_OUT}/striker_window_${name})
  set_tests_properties(driver_striker_window_${name} PROPERTIES LABELS "regression;agreement" TIMEOUT 300)
endforeach()

# The window that grows (issue 15) under an implicit stepper too: Newmark's run across 49 changes
# against Newmark's full chain (the same bounds: the window's grains never saw the overlap).
add_test(NAME driver_striker_window_coupled_striker_window_grows_newmark
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_striker_window.py $<TARGET_FILE:grainbridge>
          ${PROJECT_SOURCE_DIR}/input/coupled_striker_window_grows.xml ${GB_OUT}/striker_window_grows_newmark
          --set "Piro/Solver Type=Newmark" --set "Piro/Newmark/Final Time=2.0e-4" --set "Piro/Newmark/Time Step=4.0e-8")
set_tests_properties(driver_striker_window_coupled_striker_window_grows_newmark PROPERTIES
  LABELS "regression;agreement" TIMEOUT 300)

# The same window grown by the Strain Gradient criterion (issue 15, criterion (c)): 1e-3 1/m, ~1e-3
# of the impact front's gradient (peak strain ~1e-3 over ~1 mm). The same bounds; measured: 49
# changes, the grains 2.1e-8 off the full chain's.
add_test(NAME driver_striker_window_coupled_striker_window_grows_gradient
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_striker_window.py $<TARGET_FILE:grainbridge>
          ${PROJECT_SOURCE_DIR}/input/coupled_striker_window_grows.xml ${GB_OUT}/striker_window_grows_gradient
          --min-changes 49 --criterion "Strain Gradient" "Gradient Threshold=1e-3")
set_tests_properties(driver_striker_window_coupled_striker_window_grows_gradient PROPERTIES
  LABELS "regression;agreement" TIMEOUT 300)

# A window that grows into an explicit mesh (a fine band, graded elements beyond: the layout of
# drivers/bench/striker_window_cost.py at N = 1000): the striker's record and the broken bonds are
# the full chain's, and 1 and 2 ranks agree to 1e-12 (check_graded_window.py).
add_test(NAME driver_graded_window
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_graded_window.py $<TARGET_FILE:grainbridge>
          ${GB_OUT}/graded_window ${MPIEXEC_EXECUTABLE})
set_tests_properties(driver_graded_window PROPERTIES PROCESSORS 2 LABELS "regression;mpi;agreement" TIMEOUT 300
  ENVIRONMENT "${GB_MPI_TEST_ENVIRONMENT}")

# A window that grows while bonds break (issue 15 on issue 14's scene): the breaking striker bar
# with Coupling -> Refinement (Axial Strain 2e-7, 1e-3 of the wave's peak; 4 elements of buffer),
# to 50 us: 9 changes, and bonds break after a change (the stepper's force-jump correction runs on
# the grown model). The same bonds at the same steps as the 60-grain chain, ids mapped through
# window_changes.csv; the striker's record and the grains as for the window above.
add_test(NAME driver_striker_window_coupled_striker_breaks_bonds_grows
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_striker_window.py $<TARGET_FILE:grainbridge>
          ${PROJECT_SOURCE_DIR}/input/coupled_striker_breaks_bonds.xml ${GB_OUT}/striker_window_breaks_grows
          --min-changes 9 --set "Coupling/Refinement/Criterion=Axial Strain" --set "Coupling/Refinement/Threshold=2e-7"
          --set "Coupling/Refinement/Buffer Elements=4" --set "Piro/Central Difference/Final Time=5e-5")
set_tests_properties(driver_striker_window_coupled_striker_breaks_bonds_grows PROPERTIES
  LABELS "regression;agreement" TIMEOUT 300)

# A window that grows late (the wave already in the strip that becomes grains): the energy jump of
# each change is listed, summed into window_energy and closes the balance; the tables hold each
# step's layout (check_window_bookkeeping.py).
add_test(NAME driver_window_bookkeeping
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_window_bookkeeping.py $<TARGET_FILE:grainbridge>
          ${PROJECT_SOURCE_DIR}/input/coupled_striker_window_grows.xml ${GB_OUT}/window_bookkeeping)
set_tests_properties(driver_window_bookkeeping PROPERTIES LABELS "regression" TIMEOUT 300)

# Output failures are collective: a bad output directory (below a regular file, or a regular
# file) is bad input, exit 2 naming it, nothing written; a file that cannot be written during
# the run (energy.csv, summary.json, vtk/) stops it, exit 3 naming the file; on 1 and 2 ranks,
# where rank 0's failure once left the other rank waiting forever (TIMEOUT: a hang fails).
# Issue 17: a read-only file system (the directory, or a path below it) is bad input too; a full
# disk (1 MiB tmpfs, full before or during the run) stops the run with exit 3 naming the file,
# whole rows only, no lying summary.json. The tmpfs cases need root (mount): skipped (77) without.
foreach(case below_file is_file energy_csv summary_json vtk_dir read_only below_read_only
             disk_full_before disk_full_during)
  foreach(np 1 2)
    gb_driver_check(driver_output_failure_${case}_np${np} check_output_failures.py ${np} 60
                    ${PROJECT_SOURCE_DIR}/input/dem_axial_compression.xml ${GB_OUT}/output_failure_${case}_np${np} ${case})
  endforeach()
endforeach()

# Issue 17: SIGTERM / SIGINT stop a run at the end of a step on every rank (sent to one rank
# only on 2), exit 128 + signal, summary.json "interrupted", whole rows; SIGKILL leaves whole
# rows and never an earlier run's "completed" summary.json (check_interruption.py).
foreach(case sigterm sigint sigkill)
  foreach(np 1 2)
    gb_driver_check(driver_interrupt_${case}_np${np} check_interruption.py ${np} 200
                    ${PROJECT_SOURCE_DIR}/input/dem_axial_pulse.xml ${GB_OUT}/interrupt_${case}_np${np} ${case})
  endforeach()
endforeach()

# Issue 17, item 1: a run stopped by SIGKILL or SIGTERM after a checkpoint and continued with
# --restart writes byte for byte what the uninterrupted run writes (an explicit chain with VTK,
# 1 and 2 ranks; the breaking chain, whose bonds carry history; a partitioned coupled Newmark
# run); a checkpoint of 2 ranks continues on 1 within 1e-12 (a monolithic coupled Newmark run and
# the breaking chain: scenes whose 1- and 2-rank runs agree to that; the striker, whose record
# striker.csv continues too, alone and in a coupled bar; a heterogeneous chain, whose realized values are rebuilt from the
# scene and its seed, not stored); a run extended to a later Final
# Time equals the longer run; bad restarts are refused (check_restart.py).
foreach(case "sigkill;1;dem_axial_pulse" "sigkill;2;dem_axial_pulse" "sigkill;1;dem_chain_breaks_at_weakest_bond"
             "sigterm;2;dem_chain_breaks_at_weakest_bond" "sigkill;1;coupled_axial_pulse_bridging_scale_partitioned"
             "ranks;2;coupled_axial_pulse_bridging_scale" "ranks;2;dem_chain_breaks_at_weakest_bond"
             "extend;1;coupled_axial_pulse_bridging_scale_partitioned" "refuse;1;dem_axial_pulse"
             "sigkill;1;coupled_axial_pulse_handshake_damping"
             "sigterm;2;dem_striker_hits_chain" "sigkill;1;dem_heterogeneous_chain_breaks"
             "ranks;2;dem_heterogeneous_chain_breaks"
             "sigkill;1;coupled_axial_pulse_multirate" "ranks;2;coupled_axial_pulse_multirate"
             "sigkill;1;coupled_axial_tension_pulse_breaks" "sigkill;1;coupled_striker_hits_chain")
  list(GET case 0 name)
  list(GET case 1 np)
  list(GET case 2 scene)
  gb_driver_check(driver_restart_${name}_${scene}_np${np} check_restart.py ${np} 300
                  ${PROJECT_SOURCE_DIR}/input/${scene}.xml ${GB_OUT}/restart_${name}_${scene}_np${np} ${name})
endforeach()

# Label agreement (Release runs them, the sanitizer pass leaves them out: tools/dev): restarts of
# coupled scenes whose checkpoint code the sanitizers see in the Bridging Scale restarts above
# (sigkill, ranks, extend) and the multi-time-step sigkill; these compare a restarted run's tables
# with an uninterrupted run's, as ranks_agree_* compare rank counts (29-40 s each there).
set_property(TEST driver_restart_sigkill_coupled_axial_pulse_handshake_damping_np1
             driver_restart_ranks_coupled_axial_pulse_multirate_np2
             driver_restart_sigkill_coupled_axial_tension_pulse_breaks_np1
             driver_restart_sigkill_coupled_striker_hits_chain_np1
             APPEND PROPERTY LABELS agreement)

# Issue 17: the output directory is locked for a run (1 and 2 ranks), cleared of an earlier run's
# outputs, planted links are not followed, summary.json stays valid JSON for any Title bytes
# (check_output_directory.py).
foreach(case "lock;1" "lock;2" "stale;1" "symlink;1" "title_utf8;1")
  list(GET case 0 name)
  list(GET case 1 np)
  gb_driver_check(driver_output_directory_${name}_np${np} check_output_directory.py ${np} 200
                  ${PROJECT_SOURCE_DIR}/input ${GB_OUT}/output_directory_${name}_np${np} ${name})
endforeach()

# SceneRunner stays in build / run / report pieces a reader can follow: no function over 60 lines.
add_test(NAME driver_scene_runner_function_length
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_function_length.py
          ${PROJECT_SOURCE_DIR}/drivers/grainbridge/SceneRunner.cpp 60)

add_test(NAME driver_help COMMAND grainbridge --help)
set_tests_properties(driver_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: grainbridge SCENE.xml")
add_test(NAME driver_without_scene COMMAND grainbridge)
set_tests_properties(driver_without_scene PROPERTIES WILL_FAIL TRUE)

# The committed scene reference is generated from the validators and must not drift from them.
add_test(NAME input_reference_is_current
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_reference.py $<TARGET_FILE:grainbridge>
          ${PROJECT_SOURCE_DIR}/docs/input-reference.md)

# The docs name only what exists: every input/ scene listed in docs/scenes.md, the GoogleTest
# names and class names they cite, their relative links (check_docs.py says what it checks).
add_test(NAME docs_name_what_exists
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${PROJECT_SOURCE_DIR})

# --set PATH=VALUE overrides one scene parameter, typed and validated like the file.
add_test(NAME driver_set_override
  COMMAND grainbridge ${PROJECT_SOURCE_DIR}/input/dem_axial_compression.xml --output ${GB_OUT}/set_override
          --set "Piro/Load Stepping/Number of Steps=2" --set "Piro/Newton/Print Iterations=false")
set_tests_properties(driver_set_override PROPERTIES PASS_REGULAR_EXPRESSION "2 steps")
add_test(NAME driver_set_unknown_path
  COMMAND grainbridge ${PROJECT_SOURCE_DIR}/input/dem_axial_compression.xml --output ${GB_OUT}/set_unknown
          --set "Discrete Elements/Raduis=1e-3")
set_tests_properties(driver_set_unknown_path PROPERTIES PASS_REGULAR_EXPRESSION "no parameter of that name")
add_test(NAME driver_set_bad_value
  COMMAND grainbridge ${PROJECT_SOURCE_DIR}/input/dem_axial_compression.xml --output ${GB_OUT}/set_bad
          --set "Discrete Elements/Radius=abc")
set_tests_properties(driver_set_bad_value PROPERTIES PASS_REGULAR_EXPRESSION "not a valid double")
# --set values are read as strictly as the file's (StrictXmlSceneReader): a unit suffix or an
# array element that is no int is refused; the bool spellings are Teuchos' (yes/no/1/0 too).
add_test(NAME driver_set_value_with_unit
  COMMAND grainbridge ${PROJECT_SOURCE_DIR}/input/dem_axial_compression.xml --output ${GB_OUT}/set_unit
          --set "Discrete Elements/Radius=0.5mm")
set_tests_properties(driver_set_value_with_unit PROPERTIES PASS_REGULAR_EXPRESSION
  "--set Discrete Elements/Radius=0.5mm: parameter \"grainbridge->Discrete Elements->Radius\": value \"0.5mm\" is not a valid double")
add_test(NAME driver_set_array_element_not_int
  COMMAND grainbridge ${PROJECT_SOURCE_DIR}/input/dem_axial_compression.xml --output ${GB_OUT}/set_array
          --set "Discrete Elements/Boundary Conditions/Clamp left end/Particles={0.5}")
set_tests_properties(driver_set_array_element_not_int PROPERTIES PASS_REGULAR_EXPRESSION
  "Clamp left end->Particles\": value \"[{]0.5[}]\" is not a valid Array[(]int[)]: element 1 [(]\"0.5\"[)] is not a valid int")
add_test(NAME driver_set_teuchos_bool
  COMMAND grainbridge ${PROJECT_SOURCE_DIR}/input/dem_axial_compression.xml --output ${GB_OUT}/set_bool
          --set "Piro/Newton/Print Iterations=No" --set "Output/Plot=0")
set_tests_properties(driver_set_teuchos_bool PROPERTIES PASS_REGULAR_EXPRESSION "5 steps"
  FAIL_REGULAR_EXPRESSION "Newton 1|plot ")

# Issue 17, point 6: --set adds a documented parameter the scene lacks (a Function's Frequency,
# below a boundary condition the scene names freely: "<any name>" in the valid parameters), typed
# by the valid parameters; an undocumented one is still refused naming the path.
add_test(NAME driver_set_adds_documented_parameter
  COMMAND grainbridge ${PROJECT_SOURCE_DIR}/input/dem_axial_pulse.xml --output ${GB_OUT}/set_adds --set Output/Plot=false
          --set "Discrete Elements/Boundary Conditions/Strike right end/Function/Type=Sine"
          --set "Discrete Elements/Boundary Conditions/Strike right end/Function/Frequency=50000")
set_tests_properties(driver_set_adds_documented_parameter PROPERTIES LABELS "regression"
  PASS_REGULAR_EXPRESSION "energy  [|]T [+] U")
add_test(NAME driver_set_refuses_undocumented_parameter
  COMMAND grainbridge ${PROJECT_SOURCE_DIR}/input/dem_axial_pulse.xml --output ${GB_OUT}/set_undocumented
          --set "Discrete Elements/Boundary Conditions/Strike right end/Function/Frequenzy=5")
set_tests_properties(driver_set_refuses_undocumented_parameter PROPERTIES LABELS "regression"
  PASS_REGULAR_EXPRESSION "--set Discrete Elements/Boundary Conditions/Strike right end/Function/Frequenzy: no parameter of that name")
# --quiet wins over the scene's (or a --set) Print Iterations = true: no Newton line.
add_test(NAME driver_quiet_beats_print_iterations
  COMMAND grainbridge ${PROJECT_SOURCE_DIR}/input/dem_axial_compression.xml --output ${GB_OUT}/quiet_newton --quiet
          --set "Piro/Newton/Print Iterations=true")
set_tests_properties(driver_quiet_beats_print_iterations PROPERTIES LABELS "regression" FAIL_REGULAR_EXPRESSION "Newton|F[|][|]")

# Issue 17, point 6: values the run never reads (a Function's Frequency under Type Half Sine
# Pulse, a Newmark sublist in an explicit run) are listed in a warning and in summary.json
# (unused_parameters); run_scene.py requires [] for every scene of the repository.
add_test(NAME driver_unused_parameters_warned
  COMMAND grainbridge ${PROJECT_SOURCE_DIR}/input/dem_axial_pulse.xml --output ${GB_OUT}/unused --set Output/Plot=false
          --set "Discrete Elements/Boundary Conditions/Strike right end/Function/Frequency=5"
          --set "Piro/Newmark/Time Step=1e-6")
set_tests_properties(driver_unused_parameters_warned PROPERTIES LABELS "regression" PASS_REGULAR_EXPRESSION
  "warning: 2 parameter[(]s[)] of the scene were not used by this run:\n  grainbridge->Discrete Elements->Boundary Conditions->Strike right end->Function->Frequency\n  grainbridge->Piro->Newmark->Time Step\n")

# --quiet prints nothing on success (the outputs are still written); --verbose adds the Newton
# residuals; both at once are refused. Without a terminal the progress is one line per tenth.
add_test(NAME driver_quiet
  COMMAND grainbridge ${PROJECT_SOURCE_DIR}/input/coupled_axial_bridging_scale.xml --output ${GB_OUT}/quiet --quiet)
set_tests_properties(driver_quiet PROPERTIES FAIL_REGULAR_EXPRESSION "step|outputs|grainbridge:")
add_test(NAME driver_verbose
  COMMAND grainbridge ${PROJECT_SOURCE_DIR}/input/coupled_axial_bridging_scale.xml --output ${GB_OUT}/verbose --verbose)
set_tests_properties(driver_verbose PROPERTIES PASS_REGULAR_EXPRESSION "Newton 1 +\\|\\|F\\|\\|.*step 5  t = 1  100 %")
add_test(NAME driver_quiet_and_verbose
  COMMAND grainbridge ${PROJECT_SOURCE_DIR}/input/coupled_axial_bridging_scale.xml --quiet --verbose)
set_tests_properties(driver_quiet_and_verbose PROPERTIES WILL_FAIL TRUE)
add_test(NAME driver_missing_scene COMMAND grainbridge ${GB_OUT}/no_such_scene.xml)
set_tests_properties(driver_missing_scene PROPERTIES PASS_REGULAR_EXPRESSION "scene file .*no_such_scene.xml does not exist")

# Output -> VTK: a coupled scene (transverse, so that every field is non-zero somewhere; Output
# Interval 2: steps 0, 2, 4 and the last, 5) with the VTK switch on, on 1 and 2 ranks (gathered
# to rank 0), and a stopped run. vtk_output_check (tests/io) reads every .vtu back with VTK,
# compares it with the tables of the same run and checks that only the stopped run's .pvd says
# it stopped.
foreach(np 1 2)
  set(dir ${GB_OUT}/vtk_output_np${np})
  set(launch)
  if(np GREATER 1)
    set(launch ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe)
  endif()
  add_test(NAME driver_vtk_output_np${np}
    COMMAND ${launch} $<TARGET_FILE:grainbridge> ${PROJECT_SOURCE_DIR}/input/coupled_transverse_bridging_scale.xml
            --output ${dir} --quiet --set Output/VTK=true --set Output/Interval=2 --set Output/Plot=false)
  set_tests_properties(driver_vtk_output_np${np} PROPERTIES FIXTURES_SETUP vtk_output_np${np}
    PROCESSORS ${np} LABELS "regression" ENVIRONMENT "${GB_MPI_TEST_ENVIRONMENT}")
  add_test(NAME driver_vtk_output_check_np${np} COMMAND vtk_output_check ${dir})
  set_tests_properties(driver_vtk_output_check_np${np} PROPERTIES FIXTURES_REQUIRED vtk_output_np${np}
    LABELS "regression")
endforeach()
# Broken bonds in VTK: a breaking DE scene on 2 ranks (each bond's code gathered to rank 0) and
# a breaking coupled scene (the coupled observer) on 1; vtk_output_check also compares each
# step's bond_failure cell data with bond_failures.csv.
foreach(case "dem_heterogeneous_chain_breaks;2" "coupled_axial_tension_pulse_breaks;1")
  list(GET case 0 scene)
  list(GET case 1 np)
  set(dir ${GB_OUT}/vtk_breaks_${scene})
  set(launch)
  if(np GREATER 1)
    set(launch ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe)
  endif()
  add_test(NAME driver_vtk_breaks_${scene}_np${np}
    COMMAND ${launch} $<TARGET_FILE:grainbridge> ${PROJECT_SOURCE_DIR}/input/${scene}.xml
            --output ${dir} --quiet --set Output/VTK=true --set Output/Interval=1000 --set Output/Plot=false)
  set_tests_properties(driver_vtk_breaks_${scene}_np${np} PROPERTIES FIXTURES_SETUP vtk_breaks_${scene}
    PROCESSORS ${np} LABELS "regression" ENVIRONMENT "${GB_MPI_TEST_ENVIRONMENT}")
  add_test(NAME driver_vtk_breaks_check_${scene} COMMAND vtk_output_check ${dir})
  set_tests_properties(driver_vtk_breaks_check_${scene} PROPERTIES FIXTURES_REQUIRED vtk_breaks_${scene}
    LABELS "regression")
endforeach()
add_test(NAME driver_vtk_output_stopped
  COMMAND grainbridge ${CMAKE_CURRENT_SOURCE_DIR}/stopping_scenes/bond_breaks.xml --output ${GB_OUT}/vtk_output_stopped
          --set Output/VTK=true --set Output/Plot=false)
# exit 3 (the bond separates): the message is the pass criterion, not the exit code
set_tests_properties(driver_vtk_output_stopped PROPERTIES FIXTURES_SETUP vtk_output_stopped
  PASS_REGULAR_EXPRESSION "run stopped: .*bond 0 between particles 0 and 1 has separated" LABELS "regression")
add_test(NAME driver_vtk_output_check_stopped COMMAND vtk_output_check ${GB_OUT}/vtk_output_stopped --stopped)
set_tests_properties(driver_vtk_output_check_stopped PROPERTIES FIXTURES_REQUIRED vtk_output_stopped
  LABELS "regression")

# Speed-accuracy study (issue 6): drivers/study/grainbridge-study --quick (N = 200, windows 10, 25
# and 50 %, Bridging Scale and Arlequin x None and Homogenized) through the real executable; the
# physics of its study.csv checked by drivers/study/check_study.py (errors against the full DE
# chain, monotone in the window, bounded by the homogenization error, reactions in equilibrium).
# gb_check_script(NAME TIMEOUT SCRIPT): a Python check run as SCRIPT GRAINBRIDGE OUTDIR.
function(gb_check_script name timeout script)
  add_test(NAME ${name} COMMAND ${Python3_EXECUTABLE} ${script} $<TARGET_FILE:grainbridge> ${GB_OUT}/${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} LABELS "regression")
endfunction()
gb_check_script(study_quick 120 ${PROJECT_SOURCE_DIR}/drivers/study/check_study.py)

# Cost growth benchmark (issue 6, drivers/bench/BenchCostGrowth.cpp): not a timing test, only the
# smallest size (N = 1000 dofs) once, so that the benchmark keeps building and running; the
# complexity fit of a single size is not asked for. Fails if a benchmark reports an error other
# than the documented skip of the coupled explicit step (non-diagonal mass).
# The sanitizer build has no benchmarks (drivers/CMakeLists.txt).
if(TARGET bench_cost_growth)
  add_test(NAME bench_cost_growth_smoke
    COMMAND $<TARGET_FILE:bench_cost_growth> --benchmark_filter=/1000$ --benchmark_min_time=0.001)
  set_tests_properties(bench_cost_growth_smoke PROPERTIES TIMEOUT 60 LABELS "regression"
    FAIL_REGULAR_EXPRESSION "ERROR OCCURRED: '(the|[^s])")
endif()

# A dynamic coupled run whose continuum is not matched to the chain (calibration None: the scene's
# quartz disc, 1/1378 of the chain's mass per length) warns that waves reflect (issue 13); the
# Homogenized scene itself has wave_speed_mismatch < 1e-12 (its check).
add_test(NAME driver_wave_speed_mismatch_warns
  COMMAND grainbridge ${PROJECT_SOURCE_DIR}/input/coupled_axial_pulse_bridging_scale.xml --output ${GB_OUT}/wave_mismatch
          --set "Coupling/Continuum Calibration=None" --set "Piro/Newmark/Final Time=2e-7")
set_tests_properties(driver_wave_speed_mismatch_warns PROPERTIES LABELS "regression"
  PASS_REGULAR_EXPRESSION "warning: the continuum's long-wave [a-z]+ speed differs from the chain's by [0-9.]+ %")

# Wave-transmission study (issue 13, item 2): drivers/study/grainbridge-waves --quick (Bridging Scale,
# h = 2d and 10d, L_p = 6d and 48d, Homogenized and None) and the physics of its waves.csv checked by
# drivers/study/check_waves.py (the sharp-junction closed form, the reflection targets at h = 2d; at
# h = 10d the handshake damping against the same band undamped, and its energy balance).
gb_check_script(waves_quick 300 ${PROJECT_SOURCE_DIR}/drivers/study/check_waves.py)

# Striker trade study (issue 14): drivers/study/grainbridge-striker-trade --quick (a heterogeneous
# 300-grain chain struck at 0.1 m/s, full DE and DE windows of 40 and 80 grains on elements of 2d
# and 5d) and drivers/study/check_striker_trade.py: the bonds broken before the overlap can be felt
# (causality) and the striker's force record are the chain's; the far-field displacement the
# wave leaves (momentum over impedance) within 5 %. Label agreement: coupled runs against full DE
# (the sanitizer pass runs the code paths in scene_coupled_striker_*).
gb_check_script(striker_trade_quick 300 ${PROJECT_SOURCE_DIR}/drivers/study/check_striker_trade.py)
set_property(TEST striker_trade_quick APPEND PROPERTY LABELS agreement)

# Hostile scene paths and texts (issue 17, point 6): 10,000 nested lists, a FIFO, a directory.
gb_check_script(driver_hostile_inputs 200 ${CMAKE_CURRENT_SOURCE_DIR}/check_hostile_inputs.py)
# Label long: the slowest checks whose code paths shorter tests run too (a wave study, the
# speed-accuracy study, the largest extreme scenes, the restarts of the 58,780-step breaking
# chain, the heterogeneous implicit indenter, whose Newmark-NOX path the 30-grain one runs).
# The Release suite runs them; the sanitizer pass (tools/dev sanitize, 2-4x slower per
# test) leaves them out to keep CI under 45 minutes (docs/verification.md, "Sanitizers").
set_property(TEST waves_quick study_quick scene_dem_indenter_heterogeneous_implicit extreme_scene_coupled_critical_step_consistent_mass_099
             extreme_scene_coupled_critical_step_099 extreme_scene_dem_explicit_chain_1e5
             driver_restart_sigkill_dem_chain_breaks_at_weakest_bond_np1
             driver_restart_sigterm_dem_chain_breaks_at_weakest_bond_np2
             driver_restart_ranks_dem_chain_breaks_at_weakest_bond_np2
             driver_restart_sigkill_dem_axial_pulse_np2
             scene_coupled_transverse_bridging_scale_partitioned_np4
             scene_coupled_axial_pulse_bridging_scale_partitioned_np3
             APPEND PROPERTY LABELS long)
# Label extended: long checks that CI leaves out (`./tools/dev test` runs -LE extended; the whole
# long suite is GRAINBRIDGE_CTEST_ARGS="-L long" ./tools/dev test). Each repeats, on more ranks,
# a check CI runs: the 58,780-step breaking chain's restarts on 2 ranks (its restart on 1 rank and
# the heterogeneous chain's 2-rank restarts run in CI) and the partitioned transverse scene on 4
# ranks (3 ranks in CI), each oversubscribing the 2 cores of CI beside ctest's second job.
# docs/performance.md, "Test suite and CI".
set_property(TEST driver_restart_sigterm_dem_chain_breaks_at_weakest_bond_np2
             driver_restart_ranks_dem_chain_breaks_at_weakest_bond_np2
             scene_coupled_transverse_bridging_scale_partitioned_np4
             APPEND PROPERTY LABELS extended)

# Issue 14: energy balance <= 1e-6 of max(T + U) in every breaking scene, at the steps where the
# scheme reaches it (dt^2 convergence, docs/verification.md "Breakable bonds"): each scene run
# with a finer Critical Step Fraction through run_scene.py --refined, which applies the scene's
# own checks as well. Labelled long (Release only, not under the sanitizers); the two longest
# (57 s and 29 s of a core) extended, out of CI.
foreach(case "dem_heterogeneous_chain_breaks;0.0051" "coupled_axial_tension_pulse_breaks;0.0084"
             "coupled_striker_breaks_bonds;0.0027" "dem_chain_breaks_at_weakest_bond;0.005")
  list(GET case 0 scene)
  list(GET case 1 fraction)
  add_test(NAME balance_refined_${scene}
    COMMAND ${Python3_EXECUTABLE} ${GB_RUN_SCENE} $<TARGET_FILE:grainbridge> ${PROJECT_SOURCE_DIR}/input/${scene}.xml
            ${GB_OUT}/balance_refined_${scene} --refined "Piro/Central Difference/Critical Step Fraction=${fraction}" 1e-6)
  set_tests_properties(balance_refined_${scene} PROPERTIES LABELS "regression;long")
endforeach()
set_property(TEST balance_refined_coupled_striker_breaks_bonds balance_refined_dem_chain_breaks_at_weakest_bond
             APPEND PROPERTY LABELS extended)

# Issue 17, point 6: seeded fuzzing of the shipped scenes (fuzz_scenes.py; docs/verification.md,
# "Fuzzing"): seed 1, 20 cases, 8 s per run before SIGTERM; the outcome of each case is checked,
# not its time (the budget only stops new cases from starting).
add_test(NAME driver_fuzz_scenes
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_scenes.py $<TARGET_FILE:grainbridge> ${GB_OUT}/fuzz
          --seed 1 --count 20 --timeout 8 --budget 50)
set_tests_properties(driver_fuzz_scenes PROPERTIES TIMEOUT 200 LABELS "regression")
gb_set_test_environment()
