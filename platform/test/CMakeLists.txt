# Unit tests of platform/: wire types, bus hardening, message checks, channel names.
uchile_add_test(messages_test SOURCES messages_test.cc LABELS protocol unit LIBS uchile_platform)
uchile_add_test(bus_test SOURCES bus_test.cc LABELS protocol unit LIBS uchile_platform)
uchile_add_test(channels_test SOURCES channels_test.cc LABELS protocol unit LIBS uchile_platform)

