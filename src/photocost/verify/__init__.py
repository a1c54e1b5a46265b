"""Verification of workbooks that come back, in stages in the order the file is read: the
package (:mod:`.package`), the structure (:mod:`.structure`), the numbers (:mod:`.numbers`),
each stage over one case made once (:mod:`.case`), run in turn by :mod:`.verifier`; the
findings, the reports and which files a path means beside them."""
