# toponav_layer_view(NAME [DIRS d...] [FILES_IN d...])
# Builds ${CMAKE_BINARY_DIR}/views/NAME, a tree of symlinks to the headers layer NAME may include:
# DIRS exposes a folder with all its subfolders, FILES_IN only the headers directly in a folder
# (so `hal` interfaces are visible to tasks but `hal/sim/...` backends are not).
# Sets TOPONAV_VIEW_NAME in the caller's scope.
function(toponav_layer_view name)
  set(root ${CMAKE_BINARY_DIR}/views/${name})
  file(REMOVE_RECURSE ${root})
  set(mode "")
  foreach(arg ${ARGN})
    if(arg STREQUAL "DIRS" OR arg STREQUAL "FILES_IN")
      set(mode ${arg})
      continue()
    endif()
    if(mode STREQUAL "DIRS")
      file(GLOB_RECURSE headers CONFIGURE_DEPENDS RELATIVE ${CMAKE_SOURCE_DIR}
           ${CMAKE_SOURCE_DIR}/${arg}/*.h)
    else()
      file(GLOB headers CONFIGURE_DEPENDS RELATIVE ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/${arg}/*.h)
    endif()
    foreach(h ${headers})
      get_filename_component(dir ${root}/${h} DIRECTORY)
      file(MAKE_DIRECTORY ${dir})
      file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${h} ${root}/${h} SYMBOLIC)
    endforeach()
  endforeach()
  file(MAKE_DIRECTORY ${root})
  set(TOPONAV_VIEW_${name} ${root} PARENT_SCOPE)
endfunction()
