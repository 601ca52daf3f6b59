# North-finding estimators, noise covariances, planner, and the analyze/plan CLI.
northseek_add_qtest(tst_northfinding SOURCES tst_northfinding.cpp sim_helpers.h
                    LIBS northseek_northfinding northseek_noise northseek_recording)
