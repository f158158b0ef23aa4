# The same example through pkg-config:
#   make PKG_CONFIG_PATH=/path/to/prefix/lib/pkgconfig
# engine_ode links libcont.so (run path set to its directory), engine_ode_static
# links libcont.a with the libraries pkg-config --static names.
PKG_CONFIG ?= pkg-config
CC ?= cc
CFLAGS ?= -O2 -std=c11 -Wall
CFLAGS += $(shell $(PKG_CONFIG) --cflags cont)
LIBDIR := $(shell $(PKG_CONFIG) --variable=libdir cont)

all: engine_ode engine_ode_static

engine_ode: engine_ode.c
	$(CC) $(CFLAGS) -o $@ $< $(shell $(PKG_CONFIG) --libs cont) -Wl,-rpath,$(LIBDIR) -lm

engine_ode_static: engine_ode.c
	$(CC) $(CFLAGS) -o $@ $< $(LIBDIR)/libcont.a $(shell $(PKG_CONFIG) --static --libs-only-other --libs-only-l cont | sed 's/-lcont//')

clean:
	rm -f engine_ode engine_ode_static

.PHONY: all clean
