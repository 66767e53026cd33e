# core/: the libraries every program stands on, lowest first. model (the science core) <- spec
# (sweep specs, points, keys, jobs) <- protocol (the plain messages between processes) <- store
# (the SQLite results database). Nothing here knows of DDS, processes or the command line.
add_subdirectory(model)
add_subdirectory(spec)
add_subdirectory(protocol)
add_subdirectory(store)
add_subdirectory(design)
