/// @file export.hpp
/// @brief The export macros: FR9DOF_API marks the core's public functions and classes
/// (fr9dof::fr9dof), FR9DOF_IO_API those of the I/O library (fr9dof::io).
///
/// Both libraries are compiled with hidden visibility (CMake CXX_VISIBILITY_PRESET hidden,
/// VISIBILITY_INLINES_HIDDEN), so a shared build exports what the headers declare and
/// nothing else: no fr9dof::detail symbol, no helper of a source file. A class is marked
/// as a whole (its members, vtable and type info: exceptions thrown across libraries are
/// caught by type); a free function on its declaration. Static builds: on ELF the
/// macros are default visibility, which changes nothing in an executable.
///
/// Windows DLLs: the build defines FR9DOF_SHARED (FR9DOF_IO_SHARED) for shared libraries
/// in their usage requirements, and FR9DOF_BUILDING_CORE (FR9DOF_BUILDING_IO) while it
/// compiles them, which selects dllexport over dllimport.
#pragma once

#if defined(_WIN32) || defined(__CYGWIN__)
#  if defined(FR9DOF_SHARED)
#    if defined(FR9DOF_BUILDING_CORE)
#      define FR9DOF_API __declspec(dllexport)
#    else
#      define FR9DOF_API __declspec(dllimport)
#    endif
#  else
#    define FR9DOF_API
#  endif
#  if defined(FR9DOF_IO_SHARED)
#    if defined(FR9DOF_BUILDING_IO)
#      define FR9DOF_IO_API __declspec(dllexport)
#    else
#      define FR9DOF_IO_API __declspec(dllimport)
#    endif
#  else
#    define FR9DOF_IO_API
#  endif
#elif defined(__GNUC__) || defined(__clang__)
#  define FR9DOF_API __attribute__((visibility("default")))
#  define FR9DOF_IO_API __attribute__((visibility("default")))
#else
#  define FR9DOF_API
#  define FR9DOF_IO_API
#endif
