"""Test and measurement support, outside the run time: it may import derive/ and SymPy.

  kernel_domains  in-domain random arguments for every generated kernel (tests, benchmarks)
  wgx_reference   the Wang-Gui-Xu kernels' 50-digit reference: the derived expressions in mpmath
"""
