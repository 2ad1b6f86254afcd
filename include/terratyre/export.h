/* TT_API marks the library's public functions: the shared library is built
 * with hidden visibility, so only these are exported to embedders and
 * language bindings. */
#ifndef TERRATYRE_EXPORT_H
#define TERRATYRE_EXPORT_H

#if defined(_WIN32) && defined(TT_BUILDING_SHARED)
#define TT_API __declspec(dllexport)
#elif defined(__GNUC__)
#define TT_API __attribute__((visibility("default")))
#else
#define TT_API
#endif

#endif
