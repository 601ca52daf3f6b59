# core/recording: gyro log reader (tst_gyro_log). Other recording suites (sessions) add their own lines here.
northseek_add_qtest(tst_gyro_log SOURCES tst_gyro_log.cpp LIBS northseek_recording)
# Logs from anywhere (issue #20): gzip, stdin, FIFOs; runs northseek-cli for the command's view of them.
find_package(ZLIB REQUIRED)
northseek_add_qtest(tst_log_stream SOURCES tst_log_stream.cpp LIBS northseek_recording ZLIB::ZLIB TIMEOUT 120)
target_compile_definitions(tst_log_stream PRIVATE NORTHSEEK_CLI_EXE="$<TARGET_FILE:northseek-cli>")
add_dependencies(tst_log_stream northseek-cli)
# The three-axis IMU log (issue 17): SessionWriter's IMU columns read back, rate_x_dps, bad IMU fields.
northseek_add_qtest(tst_imu_log SOURCES tst_imu_log.cpp LIBS northseek_recording)
# SampleColumns (issue 20): the compact record reads back bit for bit; 12 bytes a sample for a static run.
northseek_add_qtest(tst_sample_columns SOURCES tst_sample_columns.cpp LIBS northseek_recording)
# The ratesOnly fast path (issue 20): exact decimals, and every file read as the full read reads it.
northseek_add_qtest(tst_rate_scan SOURCES tst_rate_scan.cpp LIBS northseek_recording)
# samples.csv rows (issue 20): formatShortest is std::to_chars's shortest form; the writer's chunked drain.
northseek_add_qtest(tst_sample_row SOURCES tst_sample_row.cpp LIBS northseek_recording)
