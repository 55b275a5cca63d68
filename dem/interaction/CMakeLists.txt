# dem/interaction: one file per contact law (Eq. 8-12), added to wetgran_dem.
target_sources(wetgran_dem PRIVATE contactLaws.cpp willettFull.cpp contactDuration.cpp pairForceKernel.cpp)
# The force loop computes both arms of its selects: without FP traps GCC may then
# if-convert and vectorise it (we never enable FP exceptions).
# -ffp-contract=off: no fused multiply-adds, so that every variant of the kernel
# (AVX-512F, AVX2, SSE2; pairForceKernel.cpp) rounds alike: the same input gives the
# same bits on every x86-64 CPU, and the vector body and the scalar remainder of a
# loop agree.
# The property must be set in the scope of the target's directory (dem/).
set_source_files_properties(pairForceKernel.cpp DIRECTORY ${PROJECT_SOURCE_DIR}/dem
                            PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-ffp-contract=off")
