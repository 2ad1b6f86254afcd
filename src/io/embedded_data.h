/* Internal: data files compiled into the library (generated at build time). */
#ifndef TT_IO_EMBEDDED_DATA_H
#define TT_IO_EMBEDDED_DATA_H

/* data/terrains.toml, NUL-terminated */
extern const char tt_embedded_terrains[];

#endif
