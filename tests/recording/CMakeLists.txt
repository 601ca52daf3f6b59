# core/recording: gyro log reader (tst_gyro_log). Other recording suites (sessions) add their own lines here.
northseek_add_qtest(tst_gyro_log SOURCES tst_gyro_log.cpp LIBS northseek_recording)
