# Developer tools built on the libraries. virtual_lab/: the truth simulator of the 1:210
# rig that writes complete v1 sessions plus a separate truth.json (issue 7).
spudlab_library(spudlab_vlab ${CMAKE_CURRENT_SOURCE_DIR}/virtual_lab)
target_link_libraries(spudlab_vlab PUBLIC spudlab_core spudlab_acquisition)
