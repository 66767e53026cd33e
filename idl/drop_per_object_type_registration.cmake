# Run after fastddsgen: removes the registerhopsweepTypes() call that fastddsgen 2.x puts in
# every generated constructor. Each call looked up all TypeObjects by name, ~59k instructions:
# a third of the coordinator's DDS receive thread (every SampleRecord a result batch grows by)
# and 2.6% of its loop (a JobAssignment per job). hopsweep registers the types once, when the
# first participant is made (idl/participant.cc), before any content filter needs them.
#   cmake -DFILE=<generated hopsweep.cxx> -P drop_per_object_type_registration.cmake
file(READ "${FILE}" text)
string(REPLACE "    // Just to register all known types\n    registerhopsweepTypes();\n" "" stripped "${text}")
if(stripped STREQUAL text)
  message(FATAL_ERROR "${FILE}: no per-constructor registerhopsweepTypes() call found; has fastddsgen changed?")
endif()
string(FIND "${stripped}" "registerhopsweepTypes();" left)
if(NOT left EQUAL -1)
  message(FATAL_ERROR "${FILE}: a registerhopsweepTypes() call is left after stripping")
endif()
file(WRITE "${FILE}" "${stripped}")
