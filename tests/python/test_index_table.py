"""indexes.md as a reader without the thesis sees it: columns named for what they count and a
legend of E_O, E_T and E_R under the table."""

import pytest

from acoga.experiments.tables import INDEX_LEGEND, index_markdown, index_rows


def record(length, best, arrived, algorithm="aca"):
    return {"preset": "plain", "case": "c", "algorithm": algorithm, "optimal_length": 10.0, "length": length,
            "seconds": 1.0, "ants": 4, "history": {"best": best, "mean": best, "arrived": arrived}}


def cells(table, algorithm):
    header = [c.strip() for c in table.splitlines()[0].strip("|").split("|")]
    row = next(line for line in table.splitlines() if line.startswith(f"| c | {algorithm.upper()} |"))
    return dict(zip(header, (c.strip() for c in row.strip("|").split("|"))))


def test_arrived_and_at_c_star_count_runs_with_a_path_and_runs_at_c_star():
    runs = [record(10.0, [12.0, 10.0], [4, 4]),            # a path, at c*
            record(12.0, [None, 12.0], [0, 2]),            # a path, 20 % long
            record(None, [None, None], [0, 0])]            # never arrived
    # Every run arrives, none at c*: what the issue's `success % 0` hid.
    runs += [record(11.0, [11.0, 11.0], [4, 4], "ga"), record(13.0, [13.0, 13.0], [4, 4], "ga")]
    table = index_markdown(index_rows(runs))
    aca, ga = cells(table, "aca"), cells(table, "ga")
    assert (aca["arrived %"], aca["at c* %"]) == ("67", "33")
    assert (ga["arrived %"], ga["at c* %"]) == ("100", "0")
    assert aca["ants arriving %"] == f"{100 * (1 + 0.5 / 2 + 0) / 3:.1f}"
    assert "success %" not in table and "arrival %" not in table
    assert float(ga["E_O %"]) == pytest.approx(10.0) and float(ga["E_R %"]) == pytest.approx(20.0)


def test_the_legend_follows_the_table_and_says_each_index():
    table = index_markdown(index_rows([record(10.0, [10.0], [4])]))
    body, legend = table.rsplit("\n\n", 1)
    assert legend == INDEX_LEGEND and body.splitlines()[-1].startswith("| c | ACA |")
    for term in ("E_O %: the best run's gap to c*", "E_R %: the mean run's gap", "E_T %: the thesis's time index",
                 "arrived %: runs that found a path", "at c* %: runs that found a path of length c*"):
        assert term in legend
