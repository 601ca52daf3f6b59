# North-finding estimators, noise covariances, planner, and the analyze/plan CLI.
northseek_add_qtest(tst_northfinding SOURCES tst_northfinding.cpp sim_helpers.h
                    LIBS northseek_northfinding northseek_noise northseek_recording)
northseek_add_qtest(tst_northfinding_soak SOURCES tst_northfinding_soak.cpp sim_helpers.h
                    LIBS northseek_filter northseek_northfinding northseek_noise LABELS soak TIMEOUT 3600)
# analyze / plan through the built executable.
northseek_add_qtest(tst_cli_northfinding SOURCES tst_cli_northfinding.cpp sim_helpers.h
                    LIBS northseek_noise Qt6::Core)
target_compile_definitions(tst_cli_northfinding PRIVATE NORTHSEEK_CLI_EXE="$<TARGET_FILE:northseek-cli>")
add_dependencies(tst_cli_northfinding northseek-cli)
# DwellTracker: the dwell rule fed sample by sample against positionMeans / dwellMask.
northseek_add_qtest(tst_northfinding_dwell SOURCES tst_dwell_tracker.cpp sim_helpers.h
                    LIBS northseek_northfinding northseek_noise)
# When the fit widens sigma by its residuals although a noise model is given.
northseek_add_qtest(tst_fit_widening SOURCES tst_fit_widening.cpp sim_helpers.h
                    LIBS northseek_northfinding northseek_noise)
# The continuous estimator on a table with ramps, reversals, leak and wobble.
northseek_add_qtest(tst_continuous_motion SOURCES tst_continuous_motion.cpp sim_helpers.h
                    LIBS northseek_northfinding northseek_noise)
# Issue 17: the joint two-axis fit, the table tilt, levelling and the vertical gyro's latitude.
northseek_add_qtest(tst_axes SOURCES tst_axes.cpp imu_sim.h sim_helpers.h LIBS northseek_northfinding northseek_noise)
# Issue 17: the planner's axis count (two axes: sigma / sqrt 2; different noise: inverse-variance sum).
northseek_add_qtest(tst_planner_axes SOURCES tst_planner_axes.cpp LIBS northseek_northfinding)
