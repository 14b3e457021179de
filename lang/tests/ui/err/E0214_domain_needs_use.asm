problem x: cell { objects { a: robot; } }
