# Fails when an ARM or RISC-V archive or object references float, double, libm,
# heap, stdio or exception symbols. Run as:
#   cmake -DNM=arm-none-eabi-nm [-DOBJDUMP=arm-none-eabi-objdump] -DFILE=libfixel_core.a -P check-no-float.cmake
#   cmake -DNM=riscv64-unknown-elf-nm -DFILE=libfixel_core.a -P check-no-float.cmake
# core/ must run on a Cortex-M0 or an RV32IMC with no FPU and no libm; a stray
# `float` turns into soft-float calls, which this catches: __aeabi_f*/__aeabi_d*
# on ARM, libgcc's generic names (__addsf3, __muldf3, __fixsfsi, __floatsisf,
# __extendsfdf2, __eqsf2, ...) on RISC-V ilp32. A hard-float ARM build has no
# such calls (the FPU does the arithmetic inline), so with OBJDUMP the
# disassembly is checked as well: the only VFP instructions allowed are the
# moves GCC uses for 64-bit integers (vldr/vstr/vmov/vpush/vpop/vldm/vstm);
# any other (vadd, vmul, vdiv, vcvt, vsqrt, vcmp, ...) fails the check.
cmake_minimum_required(VERSION 3.16)  # IN_LIST in a -P script
if(NOT NM OR NOT FILE)
  message(FATAL_ERROR "usage: cmake -DNM=<nm> -DFILE=<archive> -P check-no-float.cmake")
endif()
execute_process(COMMAND ${NM} -u ${FILE} OUTPUT_VARIABLE undefined RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NM} failed on ${FILE}")
endif()
set(forbidden
  "__aeabi_[fd][a-z0-9]*" "__aeabi_[if]2[fd]" "__aeabi_ui2[fd]" "__aeabi_l2[fd]" "__aeabi_ul2[fd]"
  "__(add|sub|mul|div|neg|fix|float|extend|trunc)[a-z]*[sd]f[0-9]*"
  "__(add|sub|mul|div|neg)[sdtx]f[23]" "__(eq|ne|lt|le|gt|ge|unord|cmp)[sdtx]f2"
  "__fix(uns)?[sdtx]f[sdt]i" "__float(un)?[sdt]i[sdtx]f" "__(extend|trunc)[hsdtx]f[hsdtx]f2"
  "__powi[sdtx]f2" "__(mul|div)[sdtx]c3"
  "sqrtf?" "powf?" "expf?" "logf?" "sinf?" "cosf?" "tanf?" "atan2f?" "floorf?" "ceilf?" "fabsf?" "roundf?" "lroundf?"
  "truncf?" "fmodf?" "exp2f?" "log2f?" "log10f?" "hypotf?" "ldexpf?" "frexpf?" "modff?" "asinf?" "acosf?" "atanf?"
  "rintf?" "lrintf?"
  "malloc" "calloc" "realloc" "free" "_Zn[wa][jm]" "_Zn[wa][jm]RKSt9nothrow_t" "_Zd[la]Pv[jm]?"
  "printf" "sprintf" "snprintf" "puts" "putchar" "fwrite"
  "__cxa_throw" "__cxa_allocate_exception" "__gxx_personality_v0" "_ZTI[A-Za-z0-9_]*"
  "__cxa_begin_catch" "_Unwind_[A-Za-z_]*")
set(hits "")
string(REPLACE "\n" ";" lines "${undefined}")
foreach(line IN LISTS lines)
  string(STRIP "${line}" line)
  string(REGEX REPLACE "^U[ \t]+" "" sym "${line}")
  foreach(pat IN LISTS forbidden)
    if(sym MATCHES "^(${pat})$")
      list(APPEND hits "${sym}")
    endif()
  endforeach()
endforeach()
list(REMOVE_DUPLICATES hits)
if(hits)
  list(JOIN hits ", " hits_text)
  message(FATAL_ERROR "${FILE} references forbidden symbols: ${hits_text}")
endif()

if(OBJDUMP)
  execute_process(COMMAND ${OBJDUMP} -d ${FILE} OUTPUT_VARIABLE disasm RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${OBJDUMP} -d failed on ${FILE}")
  endif()
  # objdump -d: "<addr>:\t<bytes> \t<mnemonic>[.<cond/type>]\t<operands>". Every Thumb/ARM
  # mnemonic that starts with "v" is a VFP/SIMD instruction.
  set(vfp_moves vldr vstr vmov vpush vpop vldm vldmia vldmdb vstm vstmia vstmdb)
  set(vfp_hits "")
  set(func "?")
  # Brackets would make CMake's list splitting merge lines ([pc, #8] is balanced, but be safe).
  string(REGEX REPLACE "[][;]" " " disasm "${disasm}")
  string(REPLACE "\n" ";" dlines "${disasm}")
  foreach(line IN LISTS dlines)
    if(line MATCHES "^[0-9a-f]+ <([^>]+)>:$")
      set(func "${CMAKE_MATCH_1}")
    elseif(line MATCHES "^ +[0-9a-f]+:\t[^\t]*\t(v[a-z0-9]*)")
      set(mnemonic "${CMAKE_MATCH_1}")
      # A move inside an IT block carries its condition (vmoveq).
      string(REGEX REPLACE "(eq|ne|cs|cc|hs|lo|mi|pl|vs|vc|hi|ls|ge|lt|gt|le|al)$" "" op "${mnemonic}")
      if(NOT op IN_LIST vfp_moves AND NOT mnemonic IN_LIST vfp_moves)
        list(APPEND vfp_hits "${mnemonic} in ${func}")
      endif()
    endif()
  endforeach()
  list(REMOVE_DUPLICATES vfp_hits)
  if(vfp_hits)
    list(JOIN vfp_hits ", " vfp_text)
    message(FATAL_ERROR "${FILE} contains VFP arithmetic (float or double code): ${vfp_text}")
  endif()
endif()
message(STATUS "no-float check passed: ${FILE}")
