"""Verification of workbooks that come back: findings, audit, recomputation, reports."""
