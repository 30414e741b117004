#!/usr/bin/env bash
# the installed package as a user gets it: `cmake --install` into a temporary prefix; every
# public header compiles alone against the package's targets and names nothing of the command
# line or the stages; examples/own_loop builds against the prefix alone, stands through a push
# with the controller and falls without it; the python module imports from the prefix.
#   install_test.sh BUILD_DIR SOURCE_DIR PYTHON
set -u
build=$1 source=$2 python=$3
source "$source/tests/cli/check.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log" 2>&1 ||
  { cat "$work/install.log"; exit 1; }

headers=$(cd "$prefix/include/humanoid_balance" && ls)
check "the public headers installed: $(echo $headers)" \
  test "$(echo $headers)" = "controller.h error.h humanoid_balance.h reduced_model.h scenario_run.h"
# no quoted include but the package's own, no type of the stages (hbal::) or the command line
check "the headers include only <...> and humanoid_balance/" \
  bash -c "! grep -h '^#include \"' '$prefix/include/humanoid_balance/'*.h | grep -v '\"humanoid_balance/'"
check "the headers name no hbal:: or CLI type" \
  bash -c "! grep -nE 'hbal::|CLI::|cli/' '$prefix/include/humanoid_balance/'*.h"

# one translation unit per header, that header alone, with the package's usage requirements
mkdir -p "$work/headers"
{
  echo 'cmake_minimum_required(VERSION 3.22)'
  echo 'project(headers_alone LANGUAGES CXX)'
  echo 'set(CMAKE_CXX_STANDARD 17)'
  echo 'find_package(humanoid_balance REQUIRED)'
  echo 'add_library(headers_alone OBJECT'
  for header in $headers; do
    echo "#include <humanoid_balance/$header>" > "$work/headers/${header%.h}.cc"
    echo "  ${header%.h}.cc"
  done
  echo ')'
  echo 'target_link_libraries(headers_alone PRIVATE humanoid_balance::reduction)'
  echo 'target_compile_options(headers_alone PRIVATE -Wall -Wextra -Werror)'
} > "$work/headers/CMakeLists.txt"
check "each public header compiles alone" bash -c \
  "cmake -S '$work/headers' -B '$work/headers/build' -DCMAKE_PREFIX_PATH='$prefix' > '$work/h.log' 2>&1 &&
   cmake --build '$work/headers/build' >> '$work/h.log' 2>&1 || { tail -n 30 '$work/h.log'; false; }"

# the example, against the prefix alone
check "examples/own_loop builds against the installed package" bash -c \
  "cmake -S '$source/examples/own_loop' -B '$work/own' -DCMAKE_PREFIX_PATH='$prefix' \
     > '$work/own.log' 2>&1 && cmake --build '$work/own' >> '$work/own.log' 2>&1 ||
   { tail -n 30 '$work/own.log'; false; }"
own=$work/own/own_loop
check "own_loop runs on the installed library" bash -c \
  "ldd '$own' | grep -q '$prefix/lib/libhumanoid_balance.so'"
robot=$source/mjcf/humanoid.xml
out=$("$own" "$robot" chest 100 2>&1); status=$?
echo "     controlled, 100 N at the chest: $out"
check "controlled, robot A stands through 100 N at the chest for 0.1 s" \
  test $status -eq 0 -a "${out%% *}" = stood
out=$("$own" "$robot" chest 100 --no-control 2>&1); status=$?
echo "     without the controller: $out"
check "without the controller it falls" test $status -eq 1 -a "${out%% *}" = fell

# a mujoco 3 build's engine plugin, installed where its rpath finds the library
if [ -e "$build/plugin/libhumanoid_balance_plugin.so" ]; then
  plugin=$prefix/lib/mujoco_plugin/libhumanoid_balance_plugin.so
  check "the mujoco 3 plugin installed, on the installed library" bash -c \
    "ldd '$plugin' | grep -q 'libhumanoid_balance.so.0 => $prefix/lib/' &&
     ! ldd '$plugin' | grep -q 'not found'"
fi

found=$(PYTHONPATH=$prefix/lib/python3/dist-packages "$python" -c \
  'import humanoid_balance as hb; print(hb.__file__)' 2>&1)
check "python imports the installed module ($found)" \
  bash -c "[[ '$found' == '$prefix/lib/python3/dist-packages/humanoid_balance'* ]]"
exit $fail
