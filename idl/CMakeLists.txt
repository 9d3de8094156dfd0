# Every DDS type of groove is defined here, one .idl per message family, and compiled once by
# fastddsgen into the build tree (never into git) as the library groove::msgs. -typeobject lets
# tools build dynamic types locally; -cs keeps identifiers case-sensitive; -replace keeps the
# generated code in step with the IDL.
set(GROOVE_IDL_FAMILIES common hal control estimation planning operator system sim)
set(gen_dir ${CMAKE_BINARY_DIR}/gen/groove/msg)

set(idl_files)
set(gen_sources)
set(gen_headers)
foreach(family IN LISTS GROOVE_IDL_FAMILIES)
  list(APPEND idl_files ${CMAKE_CURRENT_SOURCE_DIR}/${family}.idl)
  foreach(suffix "" PubSubTypes TypeObject)
    list(APPEND gen_sources ${gen_dir}/${family}${suffix}.cxx)
    list(APPEND gen_headers ${gen_dir}/${family}${suffix}.h)
  endforeach()
endforeach()

add_custom_command(
  OUTPUT ${gen_sources} ${gen_headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
  COMMAND ${GROOVE_FASTDDSGEN} -cs -replace -typeobject -I ${CMAKE_CURRENT_SOURCE_DIR} -d ${gen_dir} ${idl_files}
  DEPENDS ${idl_files}
  COMMENT "fastddsgen: generating groove message types"
  VERBATIM)

add_library(groove_msgs STATIC ${gen_sources})
target_include_directories(groove_msgs PUBLIC ${CMAKE_BINARY_DIR}/gen)
target_link_libraries(groove_msgs PUBLIC fastrtps fastcdr)
add_library(groove::msgs ALIAS groove_msgs)

# The IDL text, for tools that embed schemas (MCAP recordings).
set(GROOVE_IDL_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "groove IDL folder")
