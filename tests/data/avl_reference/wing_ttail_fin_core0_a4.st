 ---------------------------------------------------------------
 Vortex Lattice Output -- Total Forces

 Configuration: wing_ttail_fin: swept dihedral wing, vertical fin, T-tail   
     # Surfaces =   5
     # Strips   = 160
     # Vortices =4800

  Sref =  10.800       Cref = 0.93300       Bref =  12.000    
  Xref = 0.45000       Yref =  0.0000       Zref =  0.0000    

 Standard axis orientation,  X fwd, Z down         

 Run case:  -unnamed-                              

  Alpha =   4.00000     pb/2V =  -0.00000     p'b/2V =  -0.00000
  Beta  =   0.00000     qc/2V =   0.00000
  Mach  =     0.000     rb/2V =  -0.00000     r'b/2V =  -0.00000

  CXtot =   0.02467     Cltot =   0.00000     Cl'tot =   0.00000
  CYtot =   0.00000     Cmtot =  -0.35501
  CZtot =  -0.41860     Cntot =  -0.00000     Cn'tot =  -0.00000

  CLtot =   0.41930
  CDtot =   0.00459
  CDvis =   0.00000     CDind =   0.00459
  CLff  =   0.41930     CDff  =   0.00452    | Trefftz
  CYff  =   0.00000         e =    0.9289    | Plane  

   aileron         =   0.00000
   rudder          =   0.00000
   elevator        =   0.00000

 ---------------------------------------------------------------

 Stability-axis derivatives...

                             alpha                beta
                  ----------------    ----------------
 z' force CL |    CLa =   5.991564    CLb =   0.000000
 y  force CY |    CYa =   0.000000    CYb =  -0.393327
 x' mom.  Cl'|    Cla =   0.000000    Clb =  -0.130219
 y  mom.  Cm |    Cma =  -5.186509    Cmb =  -0.000000
 z' mom.  Cn'|    Cna =  -0.000000    Cnb =   0.128234

                     roll rate  p'      pitch rate  q'        yaw rate  r'
                  ----------------    ----------------    ----------------
 z' force CL |    CLp =  -0.000000    CLq =  17.532483    CLr =  -0.000000
 y  force CY |    CYp =  -0.071970    CYq =   0.000000    CYr =   0.315134
 x' mom.  Cl'|    Clp =  -0.601902    Clq =   0.000000    Clr =   0.130446
 y  mom.  Cm |    Cmp =   0.000000    Cmq = -49.008568    Cmr =   0.000000
 z' mom.  Cn'|    Cnp =  -0.031434    Cnq =  -0.000000    Cnr =  -0.104953

                  aileron      d1     rudder       d2     elevator     d3 
                  ----------------    ----------------    ----------------
 z' force CL |   CLd1 =  -0.000000   CLd2 =   0.000000   CLd3 =   0.011482
 y  force CY |   CYd1 =  -0.000762   CYd2 =  -0.004605   CYd3 =   0.000000
 x' mom.  Cl'|   Cld1 =  -0.004836   Cld2 =  -0.000495   Cld3 =  -0.000000
 y  mom.  Cm |   Cmd1 =   0.000000   Cmd2 =  -0.000000   Cmd3 =  -0.054395
 z' mom.  Cn'|   Cnd1 =  -0.000107   Cnd2 =   0.001658   Cnd3 =  -0.000000
 Trefftz drag| CDffd1 =  -0.000000 CDffd2 =   0.000000 CDffd3 =   0.000399
 span eff.   |    ed1 =  -0.000000    ed2 =  -0.000000    ed3 =  -0.031171



 Neutral point  Xnp =   1.257638

 Clb Cnr / Clr Cnb  =   0.817026    (  > 1 if spirally stable )
