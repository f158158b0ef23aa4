# The same example through pkg-config:
#   make PKG_CONFIG_PATH=/path/to/prefix/lib/pkgconfig
# vesicle links libvesflow.so (run path set to its directory), vesicle_static
# links libvesflow.a and libcont.a with the libraries pkg-config --static names.
PKG_CONFIG ?= pkg-config
CC ?= cc
CFLAGS ?= -O2 -std=c11 -Wall
CFLAGS += $(shell $(PKG_CONFIG) --cflags vesflow)
LIBDIR := $(shell $(PKG_CONFIG) --variable=libdir vesflow)

all: vesicle vesicle_static

vesicle: vesicle.c
	$(CC) $(CFLAGS) -o $@ $< $(shell $(PKG_CONFIG) --libs vesflow) -Wl,-rpath,$(LIBDIR)

vesicle_static: vesicle.c
	$(CC) $(CFLAGS) -o $@ $< -Wl,-Bstatic $(shell $(PKG_CONFIG) --libs-only-l vesflow cont | grep -o -- '-lvesflow\|-lcont' | tr '\n' ' ') -Wl,-Bdynamic \
	  $(shell $(PKG_CONFIG) --static --libs vesflow | sed 's/-lvesflow//; s/-lcont//')

clean:
	rm -f vesicle vesicle_static

.PHONY: all clean
