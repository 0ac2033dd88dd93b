# Warnings for our own targets only; third-party headers are system includes.
add_library(teamtree_warnings INTERFACE)
target_compile_options(teamtree_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(TEAMTREE_SANITIZE)
  target_compile_options(teamtree_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(teamtree_warnings INTERFACE -fsanitize=address,undefined)
endif()
install(TARGETS teamtree_warnings EXPORT teamtreeTargets)
