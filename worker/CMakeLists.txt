# worker/: the worker process library (DDS side, coming with the distributed issue) on top of
# worker/model, the pure science core.
add_subdirectory(model)
