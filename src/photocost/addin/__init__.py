"""The xlwings add-in: worksheet functions, and the maker of the xlwings Lite module."""
