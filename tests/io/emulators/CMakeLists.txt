northseek_add_qtest(tst_emulators SOURCES tst_emulators.cpp LIBS northseek_emulators northseek_noise northseek_codecs)
add_dependencies(tst_emulators northseek-sim) # simExecutable drives the real binary
northseek_add_qtest(tst_xsens_emulator SOURCES tst_xsens_emulator.cpp LIBS northseek_emulators northseek_codecs)
northseek_add_qtest(tst_sensor_file SOURCES tst_sensor_file.cpp LIBS northseek_emulators northseek_noise)
northseek_add_qtest(tst_apt_emulator SOURCES tst_apt_emulator.cpp LIBS northseek_emulators northseek_codecs)
# The IMU emulators send every axis of the bench's three-axis model (issue 17).
northseek_add_qtest(tst_imu_emulators SOURCES tst_imu_emulators.cpp LIBS northseek_emulators northseek_noise northseek_codecs)
# The $GYR three-axis form from the bench's three-axis model (issue 17).
northseek_add_qtest(tst_gyr_three_axis SOURCES tst_gyr_three_axis.cpp LIBS northseek_emulators northseek_codecs)
