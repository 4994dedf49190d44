"""Result.trace hands out the C++ trace buffer itself: every column of the
5001-row trace is a strided view whose data pointer lies in that buffer (row
k, column c at buffer + k * row_bytes + 8 c), whose base is the Result, and
reading the columns allocates no array memory."""
import gc
import tracemalloc

import numpy as np

import afcis
from conftest import STUDIES


def test_trace_columns_are_views_of_the_cpp_buffer():
    result = afcis.simulate(afcis.load_study(STUDIES / "paper_2008" / "afc.toml"))
    address, row_bytes, rows = result._trace_buffer()
    assert rows == result.rows == 5001
    assert row_bytes == 15 * 8  # one TraceRow<double>: 15 doubles, no padding
    trace = result.trace
    assert list(trace) == result.columns
    for c, (name, column) in enumerate(trace.items()):
        assert column.dtype == np.float64 and column.shape == (5001,)
        assert column.ctypes.data == address + 8 * c, name  # row 0 of column c inside the C++ rows
        assert column.strides == (row_bytes,), name         # a copy would be contiguous (8)
        assert not column.flags.owndata and not column.flags.writeable
        assert column.base is result
    # views of one buffer: the time column read through the body column's pointer
    body = trace["body_disp_m"]
    assert np.shares_memory(body, trace["time_s"]) is False  # interleaved, never the same bytes
    assert np.may_share_memory(body, trace["time_s"])        # but within the same buffer


def test_reading_the_trace_copies_nothing():
    result = afcis.simulate(afcis.load_study(STUDIES / "paper_2008" / "afc.toml"))
    gc.collect()
    tracemalloc.start()
    before = tracemalloc.take_snapshot()
    columns = result.trace
    total = sum(float(column[-1]) for column in columns.values())  # touch every column
    after = tracemalloc.take_snapshot()
    tracemalloc.stop()
    grown = sum(stat.size_diff for stat in after.compare_to(before, "filename"))
    one_column = 5001 * 8
    assert grown < one_column, f"{grown} bytes allocated reading 15 columns of {one_column} bytes"
    assert np.isfinite(total)


def test_the_views_keep_the_result_alive():
    column = afcis.simulate(afcis.load_study(STUDIES / "paper_2008" / "afc.toml")).trace["body_acc_mps2"]
    gc.collect()
    assert column.base.rows == 5001  # the Result lives on as the view's base
    assert np.isfinite(column).all()
