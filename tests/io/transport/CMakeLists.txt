northseek_add_qtest(tst_transport SOURCES tst_transport.cpp LIBS northseek_io util)
