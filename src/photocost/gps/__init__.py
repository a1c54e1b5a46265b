"""GPS-era planning (HR-342): flight and control plans, camera positions, GPS savings."""
