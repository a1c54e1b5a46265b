"""Bids: line items and markups, and the exports (xlsx, pdf, csv)."""
