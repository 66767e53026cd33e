hopsweep_add_test(idl/wire LIBS hopsweep_dds)
hopsweep_add_test(idl/identity LIBS hopsweep_dds)
hopsweep_add_test(idl/writer_identities LIBS hopsweep_dds)
