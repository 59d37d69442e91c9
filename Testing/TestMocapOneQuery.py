"""One query, one answer: `mocap query` and mocap.query (a default vtkMocapQueryFilter, its
properties the core's query parameters) give the same hits, scores and relevances, with the
features chosen from the example and with named features."""
import os
import subprocess
import sys

import mocap
from checks import check, finish

data, executable, scratch = sys.argv[1], sys.argv[2], sys.argv[3]
index_path = os.path.join(scratch, "TestMocapOneQuery.mocapidx")
subprocess.run([executable, "index", "-q", "-o", index_path, os.path.join(data, "hdm05")],
               check=True, stdout=subprocess.DEVNULL)
example = os.path.join(data, "hdm05", "squat1Reps", "HDM_bd_squat1Reps_001_120.amc")

index = mocap.vtkMocapIndex()
check(index.Load(index_path) == 1, "the index loads")


def as_csv(table):
    """The hit table in the columns and number formats of `mocap query --format csv`."""
    rows = ["rank,document,start_frame,end_frame,start_time,end_time,segments,mismatches,score,"
            "relevance"]
    for r in range(table.GetNumberOfRows()):
        value = lambda name: table.GetValueByName(r, name)
        rows.append("%d,%s,%d,%d,%.4f,%.4f,%d,%d,%.4f,%.3f" % (
            value("Rank").ToInt(), value("Document").ToString(), value("StartFrame").ToInt(),
            value("EndFrame").ToInt(), value("StartTime").ToDouble(), value("EndTime").ToDouble(),
            value("Segments").ToInt(), value("Mismatches").ToInt(), value("Score").ToDouble(),
            value("Relevance").ToDouble()))
    return "\n".join(rows) + "\n"


for options, properties in (([], {}),
                            (["--features", "A.kneeRightAngle,A.kneeLeftAngle", "--mismatches", "1"],
                             {"Features": "A.kneeRightAngle,A.kneeLeftAngle", "Mismatches": 1})):
    command = subprocess.run([executable, "query", index_path, "--example", example,
                              "--format", "csv"] + options,
                             check=True, capture_output=True, text=True).stdout
    reader = mocap.vtkMocapReader()
    reader.SetFileName(example)
    reader.SetIndex(index)  # read as indexed, as the command reads an indexed example
    scripted = as_csv(mocap.query(index, reader, **properties).GetOutput())
    what = " ".join(options) or "the automatic choice"
    check(command.count("\n") > 5, what + ": hits found")
    check(scripted == command, what + ": mocap.query gives mocap query's hits\n" + scripted +
          "\n" + command)

os.remove(index_path)
finish()
