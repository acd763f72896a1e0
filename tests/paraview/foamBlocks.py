"""The leaves of a dataset ParaView's OpenFOAM reader returns, with their block paths."""


def blocks(dataset, path=""):
    """(name, leaf dataset) of a multiblock tree."""
    if dataset is None:
        return
    if dataset.IsA("vtkMultiBlockDataSet"):
        for i in range(dataset.GetNumberOfBlocks()):
            name = ""
            if dataset.HasMetaData(i):
                name = dataset.GetMetaData(i).Get(dataset.NAME()) or ""
            yield from blocks(dataset.GetBlock(i), f"{path}/{name}")
    else:
        yield path, dataset
