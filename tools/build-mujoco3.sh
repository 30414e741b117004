#!/usr/bin/env bash
# builds mujoco 3.x and installs it under PREFIX (PREFIX/include/mujoco, PREFIX/lib), for
# HBAL_MUJOCO_ROOT=PREFIX tools/build.sh BUILD_DIR (docs/reference.md#mujoco-3). about 2 minutes
# on 2 cores.
#
#   tools/build-mujoco3.sh SRC PREFIX [BUILD_DIR]     BUILD_DIR: default PREFIX.build
#
# SRC is one of
# - a folder holding a release's source tarball (mujoco-3.*.tar.xz), the build's stand-ins for
#   what mujoco's cmake would download (bookworm-deps.cmake: debian 12's -dev packages) and
#   vendor/ (the two header-only libraries debian 12 lacks), as ../shared/mujoco3 is: nothing is
#   downloaded;
# - a mujoco source tree (a checkout of a release tag, or a tarball unpacked): mujoco's cmake
#   downloads its dependencies unless HBAL_MUJOCO_DEPS=DIR names a folder with
#   bookworm-deps.cmake and vendor/ as above.
# installs the debian packages the build needs (cmake, ninja, libccd, lodepng, qhull,
# tinyobjloader, tinyxml2).
set -euo pipefail
if [ $# -lt 2 ] || [ $# -gt 3 ]; then
  echo "usage: tools/build-mujoco3.sh SRC PREFIX [BUILD_DIR]" >&2
  exit 2
fi
src=$(realpath "$1")
prefix=$(realpath -m "$2")
build=$(realpath -m "${3:-$prefix.build}")

packages=(cmake ninja-build libccd-dev liblodepng-dev libqhull-dev libtinyobjloader-dev
          libtinyxml2-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "build-mujoco3: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null ||
    { "${sudo_cmd[@]}" apt-get update -qq &&
      "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null; }
fi

mkdir -p "$build"
deps=${HBAL_MUJOCO_DEPS:+$(realpath "$HBAL_MUJOCO_DEPS")}
if [ -f "$src/CMakeLists.txt" ]; then
  tree=$src
else
  tarballs=("$src"/mujoco-3.*.tar.xz)
  if [ ! -f "${tarballs[0]}" ] || [ ${#tarballs[@]} -ne 1 ]; then
    echo "build-mujoco3: error: $1 is neither a mujoco source tree (CMakeLists.txt) nor a folder" \
         "with one mujoco-3.*.tar.xz" >&2
    exit 1
  fi
  tarball=${tarballs[0]}
  deps=${deps:-$src}
  # unpacked into the build folder once per tarball (src may be read-only)
  tree=$build/src
  stamp=$build/src.from
  if [ "$(cat "$stamp" 2>/dev/null)" != "$tarball" ] || [ ! -f "$tree/CMakeLists.txt" ]; then
    rm -rf "$tree" && mkdir -p "$tree"
    tar -xJf "$tarball" -C "$tree" --strip-components=1
    echo "$tarball" > "$stamp"
  fi
fi

dependency_flags=()
if [ -n "$deps" ]; then
  for needed in bookworm-deps.cmake vendor; do
    [ -e "$deps/$needed" ] || { echo "build-mujoco3: error: $deps has no $needed" >&2; exit 1; }
  done
  # a writable copy beside the include file, which finds vendor/ beside itself; the edit is the
  # one mujoco's own cmake makes to this header (a copy in a range-for that gcc warns of)
  if [ "$(cat "$build/deps.from" 2>/dev/null)" != "$deps" ]; then
    rm -rf "$build/deps" && mkdir -p "$build/deps"
    cp -r "$deps/vendor" "$deps/bookworm-deps.cmake" "$build/deps/"
    chmod -R u+w "$build/deps"
    echo "$deps" > "$build/deps.from"
  fi
  header=$build/deps/vendor/TriangleMeshDistance/TriangleMeshDistance/include/tmd
  header=$header/TriangleMeshDistance.h
  if [ -f "$header" ]; then
    copy='for (const auto edge_count : edges_count) {'
    reference='for (const auto\& edge_count : edges_count) {'
    sed -i "s/$copy/$reference/" "$header"
  fi
  dependency_flags=(-DCMAKE_PROJECT_mujoco_INCLUDE="$build/deps/bookworm-deps.cmake"
                    -DFETCHCONTENT_FULLY_DISCONNECTED=ON)
fi

version=$(sed -n 's/^#define mjVERSION_HEADER \([0-9]*\).*/\1/p' "$tree/include/mujoco/mujoco.h")
if [ -z "$version" ] || [ "$version" -lt 300 ]; then
  echo "build-mujoco3: error: $tree is not mujoco 3 (mjVERSION_HEADER ${version:-missing})" >&2
  exit 1
fi
echo "build-mujoco3: mujoco (mjVERSION_HEADER $version) from $tree into $prefix"
log=$build/build-mujoco3.log
# with lld installed mujoco's cmake picks -fuse-ld=lld, which with gcc's lto writes an empty
# libmujoco.so: gnu ld
cmake -G Ninja -S "$tree" -B "$build/out" -DCMAKE_BUILD_TYPE=Release "${dependency_flags[@]}" \
  -DSUPPORTS_LLD=OFF -DSUPPORTS_GOLD=OFF -DMUJOCO_BUILD_EXAMPLES=OFF -DMUJOCO_BUILD_SIMULATE=OFF \
  -DMUJOCO_BUILD_TESTS=OFF -DMUJOCO_TEST_PYTHON_UTIL=OFF -DCMAKE_INSTALL_PREFIX="$prefix" \
  > "$log" 2>&1 || { tail -n 40 "$log"; exit 1; }
ninja -C "$build/out" -j "$(nproc)" >> "$log" 2>&1 || { tail -n 40 "$log"; exit 1; }
ninja -C "$build/out" install >> "$log" 2>&1 || { tail -n 40 "$log"; exit 1; }
library=$(find "$prefix/lib" -maxdepth 1 -name 'libmujoco.so.3*' -type f | head -n 1)
if [ -z "$library" ] || [ ! -s "$library" ]; then
  echo "build-mujoco3: error: no libmujoco.so.3* in $prefix/lib (log: $log)" >&2
  exit 1
fi
echo "build-mujoco3: ok: $library"
