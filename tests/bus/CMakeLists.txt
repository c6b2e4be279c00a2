# The bus's wire mapping (acs::bus): every field of every message, both ways, bit for bit.
acs_add_cpputest(bus_wire SOURCES test_wire.cpp LIBS acs::bus)
