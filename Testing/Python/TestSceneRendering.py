"""Baseline image: a Synthetic Scene volume-rendered with a fixed transfer function and camera."""

from paraview.simple import *

import sparsevr_testing as T

T.load_plugin(globals())

scene = SyntheticScene(Scene="NoisySpiral", Dimensions=[48, 48, 48], NoiseLevel=0.15)
view = CreateView("RenderView")
view.ViewSize = [300, 300]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.1, 0.1, 0.15]
display = Show(scene, view)
display.SetRepresentationType("Volume")
ColorBy(display, ("POINTS", "Intensity"))
lut = GetColorTransferFunction("Intensity")
lut.RGBPoints = [0.0, 0.2, 0.3, 0.9, 0.6, 0.9, 0.8, 0.3, 1.2, 1.0, 1.0, 1.0]
opacity = GetOpacityTransferFunction("Intensity")
opacity.Points = [0.35, 0.0, 0.5, 0.0, 1.0, 0.8, 0.5, 0.0]
view.CameraPosition = [90.0, -42.0, 80.0]
view.CameraFocalPoint = [23.5, 23.5, 23.5]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.CameraViewAngle = 30
T.compare_view(view, "SceneRendering", threshold=0.05)
print("scene rendering matches its baseline")
