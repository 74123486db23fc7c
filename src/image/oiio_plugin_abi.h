#pragma once
// The C ABI between p3ds_image and its OpenImageIO plugin (libp3ds_oiio_plugin.so).
// p3ds_image dlopen()s the plugin on first use and looks these symbols up by name; bump
// P3DS_OIIO_PLUGIN_ABI when a signature changes. Every function returns 0 on success and
// otherwise writes a NUL-terminated one-line reason into err (at most err_len bytes).
#include <stddef.h>

#define P3DS_OIIO_PLUGIN_ABI 2

/* Largest image (width x height) read as a texture or EXR: 2^26 pixels (e.g. 8192 x 8192),
   768 MiB as float RGB. Larger images are refused before any pixel is allocated. */
#define P3DS_MAX_READ_PIXELS (1LL << 26)

extern "C" {

// ABI version of the plugin (must equal P3DS_OIIO_PLUGIN_ABI).
typedef int (*p3ds_oiio_abi_fn)(void);

// Writes a float RGB image (w*h*3 floats, row 0 on top) as a 32-bit float EXR at path, with
// n string attributes keys[i] = values[i].
typedef int (*p3ds_oiio_write_exr_fn)(const char* path, int w, int h, const float* rgb, int n,
                                      const char* const* keys, const char* const* values, char* err,
                                      size_t err_len);

// Reads any image OpenImageIO can read as float RGB (grey replicated, alpha dropped). *rgb is
// allocated with malloc() and released with p3ds_oiio_free. If keys/values are non-null they
// receive malloc()ed arrays of n malloc()ed strings (string attributes), also freed with
// p3ds_oiio_free_strings.
typedef int (*p3ds_oiio_read_fn)(const char* path, int* w, int* h, float** rgb, int* n, char*** keys,
                                 char*** values, char* err, size_t err_len);
typedef void (*p3ds_oiio_free_fn)(void* p);
typedef void (*p3ds_oiio_free_strings_fn)(char** strings, int n);

// Reads the first subimage of any image OpenImageIO can read with its pixels as stored: *bits is
// 8 (one byte per channel) or 16 (native-endian uint16; sources of more than 8 bits, float
// included, clamped to [0,1]), *channels 1 (grey), 2 (grey + alpha), 3 (RGB) or 4 (RGBA), alpha
// unassociated (as the file stores it), rows top first. *frames is the number of subimages (a
// GIF's frames); format receives OpenImageIO's format name ("targa", "bmp", ...). *pixels is
// malloc()ed, freed with p3ds_oiio_free.
typedef int (*p3ds_oiio_read_stored_fn)(const char* path, int* w, int* h, int* channels, int* bits,
                                        int* frames, char* format, size_t format_len, void** pixels,
                                        char* err, size_t err_len);

// Writes n frames (each w*h*channels values of bits 8 or 16, rows top first, alpha unassociated)
// to path in the format its extension names (one frame unless the format holds several, as
// GIF). For the tests' fixtures.
typedef int (*p3ds_oiio_write_stored_fn)(const char* path, int w, int h, int channels, int bits, int n,
                                         const void* const* frames, char* err, size_t err_len);

// Renders text into a float RGB buffer (w*h*3, row 0 on top), baseline-left at (x, y).
typedef int (*p3ds_oiio_text_fn)(float* rgb, int w, int h, int x, int y, const char* text, int font_size,
                                 const float* color3, char* err, size_t err_len);
}
