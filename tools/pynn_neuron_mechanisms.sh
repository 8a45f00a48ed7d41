#!/usr/bin/env bash
# Compiles PyNN's NMODL mechanisms for Debian's pyNN.neuron, so that pyNN.neuron (the reference
# the pyNN.neuroloop backend is compared against) can be imported at all.
# Why: pyNN.neuron raises IOError at import unless <pyNN>/neuron/nmodl/x86_64/.libs/libnrnmech.so
# exists, Debian's python3-pynn does not ship it, and Debian's nrnivmodl cannot build it as is:
# it runs `make -f $prefix/bin/nrnmech_makefile` and links $prefix/lib/libnrniv.so, while
# neuron-dev puts the makefile in /usr/lib/nrn/ and neuron puts libnrniv.so in /usr/lib/nrn/.
# Fix: a small fake NRNHOME (symlinks to the real files, found with dpkg -L) inside the output
# folder. pyNN.neuron only looks inside its own package (no environment variable helps: it raises
# even when NRN_NMODL_PATH preloaded the same library), so the compiled x86_64/ folder is then
# copied into the package's nmodl/ folder, which needs root (the same place a pip install of
# PyNN puts it); --no-install skips that and prints a preload snippet instead.
#   tools/pynn_neuron_mechanisms.sh [OUT] [--no-install]   default OUT: build/pynn-neuron-mechanisms
# Needs the Debian packages neuron, neuron-dev, python3-neuron, python3-pynn, build-essential.
set -euo pipefail

out="$(dirname "$0")/../build/pynn-neuron-mechanisms" install=1
for a in "$@"; do
  case "$a" in
    --no-install) install=0 ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) out="$a" ;;
  esac
done
py=${PYTHON:-/usr/bin/python3}

# The real locations, from the packages' own file lists.
makefile=$(dpkg -L neuron-dev | grep '/nrnmech_makefile$' | head -1)
libnrniv=$(dpkg -L neuron | grep '/libnrniv\.so$' | head -1)
nocmodl=$(dpkg -L neuron-dev | grep '/bin/nocmodl$' | head -1)
nrnmain=$(dpkg -L neuron | grep '/nrn/nrnmain\.cpp$' | head -1)   # <share>/nrn/: units, hoc library
conf=$(dpkg -L neuron-dev | grep '/nrnconf\.h$' | head -1)
for f in "$makefile" "$libnrniv" "$nocmodl" "$nrnmain" "$conf"; do
  [ -f "$f" ] || { echo "pynn_neuron_mechanisms: missing a NEURON file (install neuron neuron-dev)" >&2; exit 1; }
done
nmodl=$("$py" -c 'import os, pyNN; print(os.path.join(pyNN.__path__[0], "neuron", "nmodl"))' 2>/dev/null) \
  || { echo "pynn_neuron_mechanisms: $py cannot import pyNN (install python3-pynn)" >&2; exit 1; }

mkdir -p "$out"
out=$(cd "$out" && pwd)
home="$out/nrnhome"   # prefix layout nrnivmodl and nrnmech_makefile expect: bin/ lib/ include/ share/nrn/
rm -rf "$home" "$out/mod" "$out/x86_64"
mkdir -p "$home/bin" "$home/lib" "$home/share" "$out/mod"
ln -s "$makefile" "$home/bin/nrnmech_makefile"
ln -s "$nocmodl" "$home/bin/nocmodl"
ln -s "$libnrniv" "$home/lib/libnrniv.so"
ln -s "$(dirname "$conf")" "$home/include"
ln -s "$(dirname "$nrnmain")" "$home/share/nrn"
cp "$nmodl"/*.mod "$out/mod/"   # build from a copy: nothing is written into the package here

echo "pynn_neuron_mechanisms: compiling $(ls "$out/mod" | wc -l) mechanisms from $nmodl into $out"
# -loadflags: the library's runpath names the real libnrniv folder, not only the fake prefix.
# nrnivmodl's last step, the `special` executable, fails on Debian (nrnmain.cpp wants
# InterViews' ivstream.h, which Debian does not ship); pyNN only needs the shared library.
lib="$out/x86_64/.libs/libnrnmech.so"
(cd "$out" && NRNHOME="$home" nice nrnivmodl -loadflags "-Wl,-rpath,$(dirname "$libnrniv")" mod >"$out/nrnivmodl.log" 2>&1) \
  || [ -f "$lib" ] \
  || { tail -30 "$out/nrnivmodl.log" >&2; echo "pynn_neuron_mechanisms: nrnivmodl failed, log: $out/nrnivmodl.log" >&2; exit 1; }
echo "pynn_neuron_mechanisms: built $lib"

snippet="import neuron; neuron.h.nrn_load_dll('$lib'); neuron.nrn_dll_loaded.append('$nmodl')"
if ((install)); then
  target="$nmodl/x86_64"
  if { [ ! -e "$target" ] || rm -rf "$target"; } 2>/dev/null && cp -r "$out/x86_64" "$target" 2>/dev/null; then
    echo "pynn_neuron_mechanisms: copied the build to $target (into the python3-pynn package folder,"
    echo "  as a pip install of PyNN would; undo with: rm -r $target). Plain 'import pyNN.neuron' works now:"
    echo "  $py -c \"import pyNN.neuron as sim; sim.setup(); print(sim.Population(1, sim.IF_cond_exp()))\""
    exit 0
  fi
  echo "pynn_neuron_mechanisms: cannot write $nmodl (run as root to put the mechanisms there)" >&2
fi
echo "pynn_neuron_mechanisms: without that copy, run this before 'import pyNN.neuron':"
echo "  $snippet"
