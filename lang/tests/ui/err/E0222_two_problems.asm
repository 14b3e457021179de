use test::cell;

problem p: cell { objects { r: robot; } }
problem q: cell { objects { r: robot; } }
