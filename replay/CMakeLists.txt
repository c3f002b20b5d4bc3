# Deterministic replay and what-if replay of walk logs (biped::replay): rebuilds the controller
# from a log alone and compares its outputs bit for bit.
biped_library(replay SOURCES replay.cpp PUBLIC_LIBS biped::app)
# The build identity compared with a log's "build" metadata (same definitions as biped_app).
target_compile_definitions(biped_replay PRIVATE BIPED_VERSION="${PROJECT_VERSION}"
                                                BIPED_GIT_REV="${BIPED_GIT_REV}")
