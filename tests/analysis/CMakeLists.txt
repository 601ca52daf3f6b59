# The one analysis path (core/analysis): analyze() itself, and that every output agrees with it end to end
# (northseek-cli analyze, session.json results, the report's JSON).
northseek_add_qtest(tst_analysis SOURCES tst_analysis.cpp LIBS northseek_experiment TIMEOUT 240)
target_compile_definitions(tst_analysis PRIVATE NORTHSEEK_CLI_EXE="$<TARGET_FILE:northseek-cli>")
add_dependencies(tst_analysis northseek-cli northseek-cli-report)

# Coverage of every method on the simulated paper gyro without a noise model (issue #15): `make soak`.
northseek_add_qtest(tst_analysis_soak SOURCES tst_analysis_soak.cpp LIBS northseek_analysis northseek_noise LABELS soak TIMEOUT 900)

# The Allan deviation of a positions run from the fitted model's residual, and how noise terms are written
# (issue #15 Build 5 and Build 1's unresolved terms).
northseek_add_qtest(tst_model_residual SOURCES tst_model_residual.cpp LIBS northseek_analysis northseek_noise)

# Spikes in a positions run are replaced by the local median before any estimator sees them.
northseek_add_qtest(tst_analysis_spikes SOURCES tst_analysis_spikes.cpp LIBS northseek_analysis northseek_noise)

# Issue 17: analyze() on a three-axis IMU stream: --axes, --level, the tilt and the vertical gyro's latitude.
northseek_add_qtest(tst_analysis_axes SOURCES tst_analysis_axes.cpp LIBS northseek_analysis northseek_noise)
northseek_add_qtest(tst_analysis_axes_soak SOURCES tst_analysis_axes_soak.cpp LIBS northseek_analysis northseek_noise
                    LABELS soak TIMEOUT 900)
# Issue 17 through the built northseek-cli on the simulated bench's VectorNav IMU: run fuses both axes, levelling.
northseek_add_qtest(tst_cli_axes SOURCES tst_cli_axes.cpp ../experiment/cli_run.h LIBS Qt6::Core TIMEOUT 120)
target_include_directories(tst_cli_axes PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(tst_cli_axes PRIVATE NORTHSEEK_CLI_EXE="$<TARGET_FILE:northseek-cli>")
add_dependencies(tst_cli_axes northseek-cli)
# Issue 17 Build 4: several single-axis gyros on one table fused with their own noise models (closed forms,
# a short Monte Carlo); the long Monte Carlo in the soak.
northseek_add_qtest(tst_table_gyros SOURCES tst_table_gyros.cpp table_gyro_sim.h LIBS northseek_analysis northseek_noise)
# The same through the built northseek-cli: simulate --gyro, analyze --gyro / the log's own gyro columns, and
# plan --axes against simulate --imu runs.
northseek_add_qtest(tst_cli_table_gyros SOURCES tst_cli_table_gyros.cpp ../experiment/cli_run.h LIBS Qt6::Core TIMEOUT 120)
target_include_directories(tst_cli_table_gyros PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(tst_cli_table_gyros PRIVATE NORTHSEEK_CLI_EXE="$<TARGET_FILE:northseek-cli>")
add_dependencies(tst_cli_table_gyros northseek-cli)
northseek_add_qtest(tst_table_gyros_soak SOURCES tst_table_gyros_soak.cpp table_gyro_sim.h LIBS northseek_analysis northseek_noise
                    LABELS soak TIMEOUT 900)
