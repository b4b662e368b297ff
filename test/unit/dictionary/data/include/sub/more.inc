/* FoamFile headers of included files are dropped. */
FoamFile
{
    version 2.0;
    format ascii;
    class dictionary;
    object more.inc;
}
fromSub 1;   // line 10
