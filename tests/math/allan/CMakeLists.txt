northseek_add_qtest(tst_allan SOURCES tst_allan.cpp LIBS northseek_allan)
