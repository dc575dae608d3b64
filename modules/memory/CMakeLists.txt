# The STM/LTM stage machine of Dayoub et al. over feature identities
# (architecture.md, `memory`). Knows nothing of images or descriptors.
evermap_add_module(memory
  SOURCES
    src/feature_memory.cpp
    src/memory_codec.cpp
    src/memory_options.cpp
  PUBLIC_DEPS
    evermap::core
)
