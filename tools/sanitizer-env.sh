# Sourced by tools/fuzz.sh and tools/sanitize.sh: how ASan, LSan and UBSan report. Open MPI
# and its helpers keep allocations until exit by design; tools/lsan.supp names them so that
# a leak report is flexstab's own.
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# Slow unwinding of allocation stacks: Open MPI has no frame pointers, and a leak must be
# traced into its library for the suppressions to match it.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:fast_unwind_on_malloc=0"
export LSAN_OPTIONS="suppressions=$here/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# dlclose kept off so that leaks inside Open MPI plugins have names the suppressions match.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader OMPI_MCA_mca_base_component_disable_dlclose=1
