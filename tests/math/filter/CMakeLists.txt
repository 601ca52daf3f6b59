# The paper's rate filter and the heading Kalman filter + RTS smoother.
northseek_add_qtest(tst_filter SOURCES tst_filter.cpp LIBS northseek_filter northseek_northfinding northseek_noise)
