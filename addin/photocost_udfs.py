"""photocost worksheet functions for Windows Excel, as classic xlwings UDFs.

Set this module as the xlwings add-in's "UDF Modules" (photocost_udfs) with this folder on its
"PYTHONPATH", click "Import Functions", and the functions below are available in every cell:

    =PHOTOCOST_VALUE(Inputs!A5:A41, Inputs!E5:E41)                     TPCOST (or any output)
    =PHOTOCOST_SIGMA(Inputs!A5:A41, Inputs!E5:E41, Inputs!F5:F41)      its 1-sigma
    =PHOTOCOST_CONTRIBUTIONS(Inputs!A5:A41, Inputs!E5:E41, Inputs!F5:F41)   the sorted table
    =PHOTOCOST_MONTECARLO(Inputs!A5:A41, Inputs!E5:E41, Inputs!F5:F41, "P80", 10000, 1)
    =PHOTOCOST_WARNINGS(Inputs!A5:A41, Inputs!E5:E41)

The functions live in the photocost package (photocost.addin.udfs), already decorated with
xlwings' ``func``; this module only puts them where the add-in looks.
"""

from photocost.addin.udfs import (  # noqa: F401 - xlwings registers what this module holds
    photocost_contributions,
    photocost_montecarlo,
    photocost_sigma,
    photocost_value,
    photocost_warnings,
)
