# P3DS_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer on everything we build.
if(P3DS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(P3DS_SANITIZED=1)
  # LeakSanitizer (GCC 12's libsanitizer, glibc 2.36) crashes at exit now and then ("Tracer
  # caught signal 11") walking the dynamic TLS of a library loaded by dlopen(): Embree, which the
  # tracer dlopen()s on the first mesh, the TBB libraries it brings (libtbb, and libtbbmalloc,
  # which TBB dlopen()s itself), and OpenImageIO with its dependencies, which the image plugin
  # (libp3ds_oiio_plugin.so, dlopen()ed for EXR and foreign textures) brings. Loaded with the
  # program instead, their TLS is static and the leak check runs; the dlopen() calls then find
  # them loaded. Sanitizer builds only: the product's programs link none of them.
  foreach(lib embree3 tbb tbbmalloc OpenImageIO OpenImageIO_Util)
    find_library(P3DS_SANITIZER_PRELOAD_${lib} NAMES ${lib})
    if(P3DS_SANITIZER_PRELOAD_${lib})
      add_link_options("LINKER:--push-state,--no-as-needed" ${P3DS_SANITIZER_PRELOAD_${lib}} "LINKER:--pop-state")
    endif()
  endforeach()
endif()
# P3DS_ASSERTS: assert() on in every build type (Release and RelWithDebInfo define NDEBUG).
if(P3DS_ASSERTS)
  add_compile_options(-UNDEBUG)
endif()
if(P3DS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "P3DS_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
