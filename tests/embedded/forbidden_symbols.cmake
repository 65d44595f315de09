# The symbols a library for the controller must not reference, and the function that finds them.
# Heap: malloc and friends, every aligned allocator, C++ new (_Znw*, _Zna*, the aligned and nothrow forms too)
# and newlib's reentrant allocator and sbrk. Exceptions and RTTI: __cxa_throw, __cxa_allocate_exception, typeinfo
# (_ZTI), the personality routine. With PRINTF, also the printf family, which on newlib-nano links the heap.
set(imin_heap_symbols "malloc|calloc|realloc|free|aligned_alloc|posix_memalign|memalign|valloc|pvalloc|_malloc_r|_calloc_r|_realloc_r|_free_r|_sbrk|_Znw|_Zna|_Zdl|_Zda")
set(imin_exception_symbols "__cxa_throw|__cxa_allocate_exception|_ZTI|__gxx_personality")
set(imin_printf_symbols "printf|sprintf|snprintf|vprintf|vsprintf|vsnprintf|_svfprintf_r|_vfprintf_r")

# Sets `result` to the undefined-symbol lines of `library` (read with `nm`) that match the forbidden lists.
function(imin_forbidden_symbols nm library printf result)
  execute_process(COMMAND ${nm} -u ${library} OUTPUT_VARIABLE undefined RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${nm} -u ${library} failed")
  endif()
  set(pattern "${imin_heap_symbols}|${imin_exception_symbols}")
  if(printf)
    set(pattern "${pattern}|${imin_printf_symbols}")
  endif()
  string(REGEX MATCHALL "[^\n]*[ \t_](${pattern})[^\n]*" bad "${undefined}")
  set(${result} "${bad}" PARENT_SCOPE)
endfunction()
