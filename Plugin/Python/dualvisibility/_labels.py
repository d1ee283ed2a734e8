"""Label-map ROI for pvpython (issue 11): per-structure visibility histograms. Imported into
dualvisibility.pv (pv.set_label_map, pv.label_histograms, pv.label_names,
pv.show_label_charts).

A label map is image data with one integer label per point (0: in no structure), on any grid
in the CT's world frame: from the patient-frame reader (NIfTI, MetaImage), an RT Structure
Set rasterised onto a grid, or any source. Each label gets its own columns in the histogram
table, "<modality> visibility [<structure>]", named by the label map's field data
("LabelNames", "LabelValues") or "label N"; label 0 is "no structure"."""
from paraview import simple

from . import pv as _pv

WHOLE_VIEW = " (whole view)"


def set_label_map(display, source, labels=None):
    """Gives a Dual Visibility Volume display the label map `source` (a source or an output
    port; None removes it). `labels`: the label values whose samples the whole histograms
    ("CT visibility", ...) count, e.g. [1] for the tumour alone (None: every label, 0
    included); the per-label columns are there for every label either way, and while
    `labels` restricts counting, the "(whole view)" columns hold what would be counted
    without it."""
    if source is not None:
        source.UpdatePipeline()
    display.LabelMap = source
    display.CountedLabels = [int(label) for label in labels] if labels else []


def label_names(table):
    """The structure names of a histogram table, by slot ("no structure" first), and their
    label values: [(name, value), ...]; [] without a label map."""
    fields = table.GetFieldData()
    names = fields.GetAbstractArray("LabelNames")
    values = fields.GetAbstractArray("LabelValues")
    if names is None or values is None:
        return []
    return [(names.GetValue(i), values.GetValue(i)) for i in range(names.GetNumberOfValues())]


def label_histograms(display, view=None):
    """Renders, then returns the per-structure histograms of the display:
    {structure: {"CT visibility": [...], "PET visibility": [...], "CT total": t, ...,
    "label": value, "counted": bool}}, and the table's notes (labels that counted nothing, the
    label map ignored) under the key None. Raises if the histograms are invalid."""
    table = _pv.histogram_table(display, view)
    reason = _pv.invalid_reason(table)
    if reason is not None:
        raise RuntimeError("visibility histograms invalid: " + reason)
    columns = _pv.table_columns(table)
    fields = table.GetFieldData()
    counted = fields.GetAbstractArray("LabelCounted")
    result = {}
    for slot, (name, value) in enumerate(label_names(table)):
        entry = {"label": value, "counted": bool(counted.GetValue(slot)) if counted else True}
        for column, values in columns.items():
            if column.endswith(" [%s]" % name):
                entry[column[: -len(name) - 3]] = values
        for modality in (n[: -len(" value")] for n in columns if n.endswith(" value")):
            total = fields.GetAbstractArray("%s total visibility [%s]" % (modality, name))
            entry[modality + " total"] = total.GetValue(0) if total is not None else 0.0
        result[name] = entry
    notes = []
    for array_name in ("LabelNotes", "LabelMapIgnoredReason"):
        array = fields.GetAbstractArray(array_name)
        if array is not None:
            notes += [array.GetValue(i) for i in range(array.GetNumberOfValues())]
    result[None] = notes
    return result


def show_label_charts(display, layout=None, modality="PET", units="SUV", structures=None,
                      view=None):
    """One line chart of `modality`'s visibility fraction per structure (each structure's
    share of its own total) against the bin value, fed by the live "Visibility Histograms"
    source; `structures`: the names to show (default: every structure but "no structure").
    Returns the chart view (placed in `layout` when given)."""
    source = _pv.histogram_source(display, view)
    table = _pv.fetch_table(source)
    names = structures or [n for n, v in label_names(table) if v != 0]
    chart = simple.CreateView("XYChartView")
    if layout is not None:
        layout.AssignView(_pv._chart_cells(layout, view or _pv.view_of(display), 1)[0], chart)
    series = simple.Show(source, chart)
    series.UseIndexForXAxis = 0
    series.XArrayName = modality + " value"
    series.SeriesVisibility = ["%s visibility fraction [%s]" % (modality, n) for n in names]
    chart.ChartTitle = "%s visibility per structure" % modality
    chart.BottomAxisTitle = "%s (%s)" % (modality, units)
    chart.LeftAxisTitle = "visibility fraction of the structure"
    return chart
