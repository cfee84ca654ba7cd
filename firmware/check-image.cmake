cmake_minimum_required(VERSION 3.25)
# Fails when a linked firmware image contains heap, stdio or soft-float code:
#   cmake -DNM=arm-none-eabi-nm -DFILE=app.elf -P check-image.cmake
# (also with riscv64-unknown-elf-nm: RISC-V soft float has libgcc's generic names)
# (cmake/check-no-float.cmake checks the core archive's undefined symbols;
# this checks what actually got linked into the ELF.)
execute_process(COMMAND ${NM} ${FILE} OUTPUT_VARIABLE syms RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NM} failed on ${FILE}")
endif()
set(forbidden "malloc" "_malloc_r" "free" "_sbrk" "printf" "_printf_r" "puts" "fwrite"
  "__aeabi_fadd" "__aeabi_fmul" "__aeabi_dadd" "__aeabi_dmul" "__aeabi_ddiv" "__aeabi_fdiv"
  "__aeabi_i2f" "__aeabi_i2d" "sqrt" "sqrtf" "pow" "powf" "__cxa_throw"
  "__addsf3" "__adddf3" "__subsf3" "__subdf3" "__mulsf3" "__muldf3" "__divsf3" "__divdf3"
  "__floatsisf" "__floatsidf" "__floatunsisf" "__floatunsidf" "__fixsfsi" "__fixdfsi"
  "__extendsfdf2" "__truncdfsf2")
string(REPLACE "\n" ";" lines "${syms}")
set(hits "")
foreach(line IN LISTS lines)
  if(line MATCHES "^[0-9a-fA-F]+ [TtWw] ([A-Za-z0-9_]+)$")
    if(CMAKE_MATCH_1 IN_LIST forbidden)
      list(APPEND hits ${CMAKE_MATCH_1})
    endif()
  endif()
endforeach()
if(hits)
  list(JOIN hits ", " t)
  message(FATAL_ERROR "${FILE} links forbidden code: ${t}")
endif()
