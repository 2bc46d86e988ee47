# The maps example as a Makefile: each pass and each map is a target, and the dependencies of
# the two RIB passes come from `ribfilter --deps --make`, so make rebuilds only what changed:
# touching checker_f.png re-bakes the texture and re-renders the beauty pass, touching
# shadow.rib re-renders the shadow pass, re-bakes key.shd and re-renders the beauty pass.
#
#   make                      # (tools on PATH, or: make BIN=../../build/bin)
#   make clean
#
# scene.rib does the same in one file (render scene.rib), with a "shadowmap" display instead
# of the zfile + txmake --shadow steps.

BIN ?=
RENDER ?= $(if $(BIN),$(BIN)/)render
TXMAKE ?= $(if $(BIN),$(BIN)/)txmake
RIBFILTER ?= $(if $(BIN),$(BIN)/)ribfilter

all: maps.tif

# Each pass writes what it reads (archives, maps, shaders; ribfilter --deps --make) into a .d
# file as it renders, as gcc -MD does for headers; make reads them on its next run. The first
# run has none yet: the beauty pass's maps are then made first because they are listed here
# (order-only: a change to them counts only through beauty.d).

# Pass 1: the key light's depth, and the shadow map baked from it.
key.z: shadow.rib
	$(RIBFILTER) --expand --deps --make key.z shadow.rib -o shadow.d
	$(RENDER) shadow.rib
key.shd: key.z
	$(TXMAKE) --shadow key.z key.shd

# The maps of the beauty pass.
checker_f.tx: checker_f.png
	$(TXMAKE) --swrap clamp --twrap clamp checker_f.png checker_f.tx
sky.tx: sky.png
	$(TXMAKE) --envlatl sky.png sky.tx

# Pass 2: the picture.
maps.tif: beauty.rib | checker_f.tx sky.tx key.shd
	$(RIBFILTER) --expand --deps --make maps.tif beauty.rib -o beauty.d
	$(RENDER) beauty.rib

-include shadow.d beauty.d

clean:
	rm -f key.z key.shd checker_f.tx sky.tx maps.tif shadow.d beauty.d

.PHONY: all clean
