# One place that gives every SeaState target the same language level, warnings and CPU baseline.
function(seastate_configure_target target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                             -Wno-sign-conversion)
    if(SEASTATE_WERROR)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
    # The default build runs on any x86-64 with AVX2 and FMA; SEASTATE_NATIVE tunes for this CPU.
    if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
      if(SEASTATE_NATIVE)
        target_compile_options(${target} PRIVATE -march=native)
      else()
        target_compile_options(${target} PRIVATE -march=x86-64-v3)
      endif()
    endif()
  endif()
endfunction()

# Unity builds for the targets whose files share heavy headers (CLI11, GoogleTest, Eigen,
# nlohmann/json): their sources are compiled 8 at a time, so that those headers are parsed, and
# their inline functions and static objects generated, once per batch instead of once per file.
# Names at file scope (anonymous namespaces, statics) must then be unique within the target.
# SEASTATE_UNITY_BUILD=OFF compiles file by file (scripts/tidy.sh checks file by file either way).
option(SEASTATE_UNITY_BUILD "Compile the targets with heavy headers in batches of 8 sources" ON)
function(seastate_unity_build target)
  if(NOT SEASTATE_UNITY_BUILD)
    return()
  endif()
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  # GCC's -Wsubobject-linkage flags a type from an anonymous namespace used in an included file
  # (meant for headers); in a batch every source is an included file, so every test fixture in an
  # anonymous namespace would be flagged.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-subobject-linkage)
  endif()
endfunction()

# Embeds a text file from data/ as a C++ string so the library needs no data files at run time.
function(seastate_embed_text output_cpp input_file symbol)
  file(READ "${input_file}" SEASTATE_EMBED_CONTENT)
  set(SEASTATE_EMBED_SYMBOL "${symbol}")
  configure_file("${PROJECT_SOURCE_DIR}/cmake/EmbeddedText.cpp.in" "${output_cpp}" @ONLY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${input_file}")
endfunction()

# One of app/'s libraries, from its folder: app/LIB/src/*.cpp and app/LIB/include/seastate/app/LIB/
# (included as <seastate/app/LIB/...>). The headers are listed too, so that AUTOMOC finds the Qt
# classes among them.
#   seastate_add_library(NAME SOURCES src/... HEADERS include/... [PUBLIC libs] [PRIVATE libs])
function(seastate_add_library name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES;HEADERS;PUBLIC;PRIVATE")
  add_library(${name} STATIC ${ARG_SOURCES} ${ARG_HEADERS})
  target_include_directories(${name} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  target_compile_definitions(${name} PRIVATE SEASTATE_VERSION="${PROJECT_VERSION}")
  seastate_configure_target(${name})
endfunction()
