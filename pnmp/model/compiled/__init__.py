"""The compiled CPU backend of the time field's planning pass: tau and grad tau by numba kernels
(``kernels``) built from a TimeField's own layers and weights (``folded_layers``, ``cpu_pass``), and the
planner's OpenBLAS threads (``blas_threads``). The torch module (``pnmp.model.network``) is the definition;
this backend refuses a network it does not compute."""
