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

  Alpha =   8.00000     pb/2V =  -0.00000     p'b/2V =  -0.00000
  Beta  =   0.00000     qc/2V =   0.00000
  Mach  =     0.000     rb/2V =  -0.00000     r'b/2V =  -0.00000

  CXtot =   0.09820     Cltot =   0.00000     Cl'tot =   0.00000
  CYtot =   0.00000     Cmtot =  -0.72298
  CZtot =  -0.82992     Cntot =   0.00000     Cn'tot =  -0.00000

  CLtot =   0.83551
  CDtot =   0.01826
  CDvis =   0.00000     CDind =   0.01826
  CLff  =   0.83681     CDff  =   0.01800    | Trefftz
  CYff  =   0.00000         e =    0.9286    | Plane  

   aileron         =   0.00000
   rudder          =   0.00000
   elevator        =   0.00000

 ---------------------------------------------------------------

 Stability-axis derivatives...

                             alpha                beta
                  ----------------    ----------------
 z' force CL |    CLa =   5.917433    CLb =  -0.000000
 y  force CY |    CYa =   0.000000    CYb =  -0.380644
 x' mom.  Cl'|    Cla =   0.000000    Clb =  -0.147975
 y  mom.  Cm |    Cma =  -5.313038    Cmb =  -0.000000
 z' mom.  Cn'|    Cna =  -0.000000    Cnb =   0.127058

                     roll rate  p'      pitch rate  q'        yaw rate  r'
                  ----------------    ----------------    ----------------
 z' force CL |    CLp =  -0.000000    CLq =  17.245981    CLr =   0.000000
 y  force CY |    CYp =   0.014347    CYq =   0.000000    CYr =   0.310821
 x' mom.  Cl'|    Clp =  -0.591354    Clq =   0.000000    Clr =   0.215722
 y  mom.  Cm |    Cmp =   0.000000    Cmq = -49.409819    Cmr =  -0.000000
 z' mom.  Cn'|    Cnp =  -0.075285    Cnq =  -0.000000    Cnr =  -0.105681

                  aileron      d1     rudder       d2     elevator     d3 
                  ----------------    ----------------    ----------------
 z' force CL |   CLd1 =   0.000000   CLd2 =  -0.000000   CLd3 =   0.011303
 y  force CY |   CYd1 =  -0.000746   CYd2 =  -0.004372   CYd3 =   0.000000
 x' mom.  Cl'|   Cld1 =  -0.004761   Cld2 =  -0.000459   Cld3 =   0.000000
 y  mom.  Cm |   Cmd1 =  -0.000000   Cmd2 =   0.000000   Cmd3 =  -0.054125
 z' mom.  Cn'|   Cnd1 =  -0.000224   Cnd2 =   0.001569   Cnd3 =  -0.000000
 Trefftz drag| CDffd1 =  -0.000000 CDffd2 =   0.000000 CDffd3 =   0.000792
 span eff.   |    ed1 =   0.000000    ed2 =  -0.000000    ed3 =  -0.015532



 Neutral point  Xnp =   1.287705

 Clb Cnr / Clr Cnb  =   0.570542    (  > 1 if spirally stable )
