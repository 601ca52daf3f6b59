# core/io: codecs/ is pure C++ over byte buffers (fuzzable, no Qt); drivers and transport build on QtSerialPort.
northseek_add_rooms(codecs emulators)
