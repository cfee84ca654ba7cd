# fixel installed with `cmake --install <fixel build> --prefix <dir>`, used from a plain
# Makefile through pkg-config:
#   PKG_CONFIG_PATH=<dir>/lib/pkgconfig make -f examples/consumers/pkg-config/Makefile [OUT=<build dir>]
CXX ?= c++
PKG_CONFIG ?= pkg-config
OUT ?= .
COMMON := $(dir $(lastword $(MAKEFILE_LIST)))../common

FIXEL_CFLAGS := $(shell $(PKG_CONFIG) --cflags fixel-core)
FIXEL_LIBS := $(shell $(PKG_CONFIG) --libs fixel-core)
ifeq ($(FIXEL_LIBS),)
$(error pkg-config found no fixel-core: set PKG_CONFIG_PATH to <prefix>/lib/pkgconfig)
endif

$(OUT)/fixel_cube: $(COMMON)/main.cpp $(COMMON)/fixel_cube.hpp
	$(CXX) -std=c++17 -O2 -Wall -Wextra $(FIXEL_CFLAGS) -I$(COMMON) -o $@ $(COMMON)/main.cpp $(FIXEL_LIBS)
