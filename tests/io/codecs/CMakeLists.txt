northseek_add_qtest(tst_codecs SOURCES tst_codecs.cpp tst_checksums.cpp tst_codec_streams.cpp LIBS northseek_codecs)
