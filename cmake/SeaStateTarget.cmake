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
