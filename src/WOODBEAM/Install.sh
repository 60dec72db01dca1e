# WOODBEAM for LAMMPS' traditional make (cd src; make yes-woodbeam / no-woodbeam):
# the default file copying (../Install.sh) plus, in Makefile.package, the LAMMPS version
# that the guards of woodbeam_compat.h need (a -D in PKG_INC) and the SIMD loops' own
# options from simd_flags.txt (target-specific CCFLAGS lines; cmake: Packages/WOODBEAM.cmake)
mode=$1
LC_ALL=C
export LC_ALL
sh ../Install.sh $mode
# yyyymmdd of "#define LAMMPS_VERSION "4 Jul 2026""
number=$(sed -n 's/^#define LAMMPS_VERSION "\([0-9]*\) \([A-Z][a-z][a-z]\) \([0-9]*\)".*/\3 \2 \1/p' ../version.h |
  awk '{ printf "%d%02d%02d", $1, (index("JanFebMarAprMayJunJulAugSepOctNovDec", $2) + 2) / 3, $3 }')
if (test -e ../Makefile.package) then
  sed -i -e 's/-DWOODBEAM_LAMMPS_VERSION_NUMBER=[0-9]* //' ../Makefile.package
  if (test $mode != 0) then
    sed -i -e "s/^PKG_INC =[ \t]*/&-DWOODBEAM_LAMMPS_VERSION_NUMBER=$number /" ../Makefile.package
  fi
fi
# the SIMD loops' options: one "FILE.o: CCFLAGS += ..." line each, tagged for removal
if (test -e ../Makefile.package) then
  sed -i -e '/# WOODBEAM simd_flags.txt$/d' ../Makefile.package
  if (test $mode != 0) then
    sed -n 's/^\([A-Za-z0-9_]*\)\.cpp \(.*\)$/\1.o: CCFLAGS += \2  # WOODBEAM simd_flags.txt/p' simd_flags.txt >> ../Makefile.package
  fi
fi
