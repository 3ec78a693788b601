"""SymPy-free pieces that both derive/ and runtime/ import; nothing in it may import sympy,
derive or runtime.

  papers      the one list of papers (PAPERS), PaperOutput, order options (derive's input hash)
  lie_series  polynomial Poisson algebra and the Lie-Hori normaliser, coefficient-agnostic
"""
