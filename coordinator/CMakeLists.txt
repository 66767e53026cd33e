# coordinator/: spec (sweep specs, grids, jobs), store (the SQLite results database), and the
# coordinator itself (scheduling, leases, DDS edge, main).
add_subdirectory(spec)
